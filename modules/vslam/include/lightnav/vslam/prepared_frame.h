#pragma once
// A frame made ready for Tracker::track before the tracker sees it, as ORB-SLAM builds its Frame
// (the features) ahead of tracking: extraction is a pure function of the images, so it can run on
// another thread (frame_pipeline.h) while the tracker is busy with the previous frame.
#include "lightnav/vslam/features.h"
#include "lightnav/vslam/rgbd_input.h"

namespace lightnav::vslam {

struct PreparedFrame {
  // The images: the later stages read them too (the flow's pyramid, depth timing, relocalisation).
  RgbdInput input;
  // Extracted from `input` by a FeatureExtractor made with the tracker's camera and
  // options().extractor (Tracker::track checks the grid layout).
  FeatureSet features;
  double load_ms = 0;     // wall time of reading and decoding `input` (set by whoever loads it)
  double extract_ms = 0;  // wall time of the extraction (set by prepareFeatures)
};

// Extracts frame.features from frame.input and times it. Throws as FeatureExtractor::extract.
void prepareFeatures(const FeatureExtractor& extractor, PreparedFrame& frame);

}  // namespace lightnav::vslam
