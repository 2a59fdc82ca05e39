// Counts heap bytes of the whole process (malloc family interposed in heap_counter.cpp), so a bench
// can report the peak extra memory of one call, including OpenCV's own cv::Mat allocations.
#ifndef EPF_BENCH_HEAP_COUNTER_HPP
#define EPF_BENCH_HEAP_COUNTER_HPP

#include <cstddef>

namespace heap_counter {

/** Bytes currently allocated. */
size_t current();
/** Sets the peak to the current value. */
void resetPeak();
/** Highest value of current() since resetPeak(). */
size_t peak();

}  // namespace heap_counter

#endif
