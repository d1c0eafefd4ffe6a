#pragma once
// The memory budget of tests/fuzz/allocation_cap.cpp (linked into fuzz_rawlog only).

namespace lightnav::fuzz {

// Starts the budget afresh for the next input: what is live now stops counting against it. Call it
// first in LLVMFuzzerTestOneInput. MRPT keeps memory from one input to the next (the range-image pool
// of CObservation3DRangeScan holds up to 5 range images, each up to the 256 MiB an allocation may
// take); counted against later inputs, that could spend the whole budget, and a later input's small
// allocations (the reader's error message) would fail where nothing is wrong with the input.
void startInputBudget() noexcept;

}  // namespace lightnav::fuzz
