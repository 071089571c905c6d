// Keeps the memory of freed large arrays in the process for the next allocation.
//
// A run allocates per-facet arrays of channels × facets floats (19 MB at 211 channels
// and 22 400 facets) stage after stage. By default glibc maps each block above 128 KiB to
// its own pages and returns them on free, so every new array faults its pages in again. On
// the virtual machines this project runs on, writing 1 GiB of fresh pages took 0.7–1.0 s
// (4 KiB pages) and up to 3.1 s (2 MiB pages the host had not backed yet) against 0.04 s for
// pages already touched, and a 211-channel run of the default scene spent 2–3.6 s of system
// time against 1.2 s with the blocks kept. Blocks up to 32 MiB (glibc's largest
// mmap threshold on 64-bit Linux) then come from the heap, and the heap's top is not trimmed.
#pragma once

namespace plenoscene {

// Call once at the start of main(), before threads start. Without glibc it does nothing.
void keepFreedMemoryForReuse();

}  // namespace plenoscene
