#pragma once
// The camera faults of [faults] (world/faults.h) applied to one rendered frame: the one place where a
// frame is lost, gets depth holes, motion blur or a lighting change. The random draws come from the
// seed and the frame's index only, so a frame's fate does not depend on which frames came before.
#include <cstdint>

#include "lightnav/render/rgbd_frame.h"
#include "lightnav/world/faults.h"

namespace lightnav::render {

// Applies the faults due at frame.timestamp in place. Returns false if the frame is lost (dropped):
// it must then reach no one (tracker, recorder).
bool applyFrameFaults(const world::FaultSpec& faults, std::uint64_t seed, RgbdFrame& frame);

}  // namespace lightnav::render
