#pragma once
// BLAS threading. Debian's OpenBLAS (the default BLAS once octave pulls in
// libopenblas0-pthread) keeps a pool of threads that busy-wait, calling
// sched_yield, after every BLAS call. reckon's matrices are a few states
// in size and its parallelism is over Monte Carlo runs, so those threads
// are pure overhead: measured, they held a two-thread Monte Carlo to
// 1.2-1.3x the one-thread rate instead of 1.9x (docs/performance.md).
namespace reckon::lti {

// Asks the BLAS in the process, if it is OpenBLAS, to use one thread (found
// by name at run time, so any other BLAS is left alone). Call at the start
// of main(). Returns true when OpenBLAS was found and set.
bool use_single_threaded_blas();

}  // namespace reckon::lti
