// Hints to the compiler for the searches' inner loops: forced inlining and unrolling.
//
// Why forced: an expansion of A* relaxes up to eight neighbours through two lambdas
// (the graph's successor loop and the search's relaxation), each pushing onto the open
// list and evaluating the heuristic. GCC 12's inliner gave up at different points as the
// loop grew (an out-of-line call per neighbour to the relaxation, to the successor loop
// or to the heuristic), each measurably slower; forced, the whole expansion is one
// straight piece of code.
#pragma once

#if defined(__GNUC__) || defined(__clang__)
/// Inline this function (or lambda) wherever it is called, whatever the inliner's budget says.
#define HAPF_ALWAYS_INLINE __attribute__((always_inline))
/// Unroll the loop that follows eight times (its moves become constants).
#define HAPF_UNROLL_8 _Pragma("GCC unroll 8")
#else
/// Inline this function (or lambda) wherever it is called, whatever the inliner's budget says.
#define HAPF_ALWAYS_INLINE
/// Unroll the loop that follows eight times (its moves become constants).
#define HAPF_UNROLL_8
#endif
