#pragma once

#include <cstddef>

namespace csmp::cli {

// Prepares the heap for a front end that will allocate about `bytes` in many
// small pieces (a deck of tens of thousands of cards): the process's heap is
// grown once to that size, marked for transparent huge pages and kept (not
// trimmed back), so that the AST, sema's expressions and the compiled program
// land in 2 MiB pages instead of faulting in 4 KiB at a time. Below a few MiB it
// does nothing. Advisory only: where the kernel or the C library cannot do it,
// the heap grows as it always would. Returns whether huge pages were asked for.
bool ReserveHeap(std::size_t bytes);

}  // namespace csmp::cli
