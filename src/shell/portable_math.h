// exp and log built only from IEEE-754 basic operations (+ - * /, exact
// scaling by powers of two), so they give the same bits on every platform
// and library version; std::exp/std::log are not required to.
//
// They are for the random distributions (random.h), whose results decide
// gameplay and so must not change between machines. Accuracy: a few ulp.
// Bit-for-bit agreement relies on no fused multiply-add contraction, which
// is the default for GCC in ISO mode (-std=c++20, as the Makefile builds).
#pragma once

namespace shell {

// e^x for finite x; 0 below -745, +infinity above 709.8.
double portable_exp(double x);

// ln x for x > 0 (-infinity for 0, NaN for negative or NaN, +inf for +inf).
double portable_log(double x);

}  // namespace shell
