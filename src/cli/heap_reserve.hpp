#pragma once

#include <cstddef>

namespace csmp::cli {

// Prepares the heap for a front end that will allocate up to `bytes` in many small
// pieces (a deck of thousands of cards): the process's heap is grown once by that
// much (address space only: a page becomes resident when touched), marked for
// transparent huge pages before anything touches it, and kept (not trimmed back),
// and blocks below 32 MiB come from it rather than from mappings of their own. The
// AST, sema's expressions and the compiled program then land in 2 MiB pages instead
// of faulting in 4 KiB at a time (on a virtual machine a first touch of a page costs
// about 10 us). Below 4 MiB, and under a limit of address space (RLIMIT_AS), it does
// nothing. Advisory only: where the kernel or the C library cannot do it, the heap
// grows as it always would. Returns whether huge pages were asked for.
bool ReserveHeap(std::size_t bytes);

}  // namespace csmp::cli
