#!/usr/bin/env python3
"""Writes the fuzz_tum seeds (folder archives, tests/fuzz/fuzz_support.h) into the current folder.
   make_tum_seeds.py IMAGES_DIR [TUM_FR1_RPY_DIR]
IMAGES_DIR holds make_image_seeds' output; TUM_FR1_RPY_DIR (../shared/data/tum_fr1_rpy_head120)
gives the fr1_rpy_* seeds their real list and ground-truth lines (TUM RGB-D, CC BY 4.0)."""
import os
import sys


def archive(name, files):
    out = b''
    for i, (fn, data) in enumerate(files):
        if isinstance(data, str):
            data = data.encode()
        out += (b'' if i == 0 else b'\n') + b'@@ ' + fn.encode() + b'\n' + data
    with open(name, 'wb') as f:
        f.write(out)


def main():
    src = sys.argv[1]
    rgb, depth, grey, jpg, d8, dbig = [open(os.path.join(src, n), 'rb').read() for n in
                                       ['rgb.png', 'depth.png', 'grey.png', 'rgb.jpg', 'depth8.png', 'depth_big.png']]
    archive('assoc_gt.tum', [
        ('rgbd_assoc.txt', '# t_rgb rgb t_depth depth\n1.000 rgb/1.png 1.001 depth/1.png\n1.033 rgb/2.png 1.034 depth/2.png\n'),
        ('groundtruth.txt', '# timestamp tx ty tz qx qy qz qw\n0.99 1 2 3 0 0 0 1\n1.01 1 2 3.1 0 0 0.7071068 0.7071068\n'
                            '1.03,1.1,2,3.2,0,0,0,1\n'),
        ('rgb/1.png', rgb), ('depth/1.png', depth), ('rgb/2.png', grey), ('depth/2.png', depth)])
    archive('lists.tum', [
        ('rgb.txt', '# color images\n# timestamp filename\n1.000 rgb/1.png\n2.000 rgb/2.png\n3.000 rgb/3.png\n'),
        ('depth.txt', '# depth maps\n1.001 depth/1.png\n2.015 depth/2.png\n3.030 depth/3.png\n'),
        ('rgb/1.png', rgb), ('rgb/2.png', rgb), ('rgb/3.png', rgb),
        ('depth/1.png', depth), ('depth/2.png', depth), ('depth/3.png', depth)])
    archive('jpeg.tum', [
        ('rgb.txt', '10.5 rgb/a.jpg\r\n10.6 rgb/b.jpg\r\n'),
        ('depth.txt', '10.49 depth/a.png\r\n10.61 depth/b.png\r\n'),
        ('rgb/a.jpg', jpg), ('rgb/b.jpg', jpg[:-40]), ('depth/a.png', depth), ('depth/b.png', depth[:-5])])
    archive('camera_ini.tum', [
        ('camera.ini', '[intrinsics]\nfx = 20\nfy = 20\ncx = 8\ncy = 6\nwidth = 16\nheight = 12\nk1 = 0.1\n'
                       'depth_factor = 1000\nbf = 2\nreadout = 0.01\n'),
        ('rgbd_assoc.txt', '5 rgb/1.png 5 depth/1.png\n6 rgb/1.png 6 depth/8bit.png\n7 rgb/1.png 7 depth/big.png\n'),
        ('rgb/1.png', rgb), ('depth/1.png', depth), ('depth/8bit.png', d8), ('depth/big.png', dbig)])
    archive('malformed_list.tum', [('rgb.txt', '1.0 rgb/1.png\nabc\n'), ('depth.txt', '1.0 depth/1.png\n')])
    archive('decreasing.tum', [('rgbd_assoc.txt', '2 rgb/1.png 2 depth/1.png\n1 rgb/1.png 1 depth/1.png\n'),
                               ('rgb/1.png', rgb), ('depth/1.png', depth)])
    if len(sys.argv) > 2:
        d = sys.argv[2]

        def head(f, n):
            with open(os.path.join(d, f)) as fh:
                return ''.join(fh.readlines()[:n])
        files = [('rgb.txt', head('rgb.txt', 7)), ('depth.txt', head('depth.txt', 7)),
                 ('groundtruth.txt', head('groundtruth.txt', 12))]
        files += [(l.split()[1], rgb) for l in head('rgb.txt', 7).splitlines() if not l.startswith('#')]
        files += [(l.split()[1], depth) for l in head('depth.txt', 7).splitlines() if not l.startswith('#')]
        archive('fr1_rpy_head.tum', files)
        assoc = head('rgbd_assoc.txt', 3)
        archive('fr1_rpy_assoc.tum', [('rgbd_assoc.txt', assoc)] + [(l.split()[1], rgb) for l in assoc.splitlines()] +
                [(l.split()[3], depth) for l in assoc.splitlines()])


if __name__ == '__main__':
    main()
