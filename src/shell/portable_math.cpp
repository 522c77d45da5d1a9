// Reproducible exp and log (see portable_math.h for why).
#include "shell/portable_math.h"

#include <cmath>
#include <limits>

namespace shell {
namespace {

// ln 2 split so that k*ln2_hi is exact for |k| < 2^11 (Cody and Waite).
constexpr double ln2_hi = 6.93147180369123816490e-01;
constexpr double ln2_lo = 1.90821492927058770002e-10;
constexpr double inv_ln2 = 1.44269504088896338700e+00;
constexpr double sqrt_half = 0.70710678118654752440;

}  // namespace

// e^x = 2^k * e^r with k = round(x / ln 2) and |r| <= ln2/2 = 0.347; e^r by
// its Taylor series to r^14 (remainder below 4e-18), evaluated by Horner.
double portable_exp(double x)
{
    if (std::isnan(x)) return x;
    if (x > 709.78) return std::numeric_limits<double>::infinity();
    if (x < -745.2) return 0.0;
    double k = std::floor(x * inv_ln2 + 0.5);
    double r = (x - k * ln2_hi) - k * ln2_lo;
    double sum = 1.0;
    for (int n = 14; n >= 1; --n) sum = 1.0 + sum * r / n;
    return std::ldexp(sum, static_cast<int>(k));
}

// x = m * 2^e with m in [sqrt(1/2), sqrt(2)); ln m = 2 atanh(z) with
// z = (m-1)/(m+1), |z| <= 0.1716, summed to z^23 (remainder below 1e-18).
double portable_log(double x)
{
    if (std::isnan(x) || x < 0) return std::numeric_limits<double>::quiet_NaN();
    if (x == 0) return -std::numeric_limits<double>::infinity();
    if (std::isinf(x)) return x;
    int e = 0;
    double m = std::frexp(x, &e);
    if (m < sqrt_half) {
        m *= 2;
        --e;
    }
    double z = (m - 1) / (m + 1);
    double z2 = z * z;
    double series = 0;
    for (int n = 23; n >= 3; n -= 2) series = (series + 1.0 / n) * z2;
    double ln_m = 2 * z * (1 + series);
    return e * ln2_hi + (e * ln2_lo + ln_m);
}

}  // namespace shell
