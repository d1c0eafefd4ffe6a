// The small images of the TUM seeds (16x12): colour, grey, 16-bit depth PNGs, a JPEG, an 8-bit "depth"
// and a 32x24 depth image, written into the current folder for make_tum_seeds.py.
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
int main() {
  cv::Mat rgb(12, 16, CV_8UC3), depth(12, 16, CV_16UC1), grey(12, 16, CV_8UC1);
  for (int r = 0; r < 12; ++r)
    for (int c = 0; c < 16; ++c) {
      rgb.at<cv::Vec3b>(r, c) = cv::Vec3b(uchar(r * 20), uchar(c * 15), uchar((r + c) * 8));
      depth.at<unsigned short>(r, c) = (unsigned short)(c == 3 ? 0 : 5000 + r * 100 + c * 10);
      grey.at<uchar>(r, c) = uchar(r * c);
    }
  cv::imwrite("rgb.png", rgb, {cv::IMWRITE_PNG_COMPRESSION, 9});
  cv::imwrite("depth.png", depth, {cv::IMWRITE_PNG_COMPRESSION, 9});
  cv::imwrite("grey.png", grey, {cv::IMWRITE_PNG_COMPRESSION, 9});
  cv::imwrite("rgb.jpg", rgb, {cv::IMWRITE_JPEG_QUALITY, 50});
  cv::imwrite("depth8.png", grey);
  cv::Mat big(24, 32, CV_16UC1, cv::Scalar(1000));
  cv::imwrite("depth_big.png", big, {cv::IMWRITE_PNG_COMPRESSION, 9});
}
