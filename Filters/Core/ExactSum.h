// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ExactSum.h
 * @brief A sum of doubles held exactly (a fixed-point accumulator over the whole double
 * range), so its value does not depend on the order of the terms nor on how they are
 * split between threads or MPI ranks. VTK-free.
 *
 * Every finite double is m 2^e with |m| < 2^53 and -1074 <= e <= 971; the accumulator
 * holds sum m 2^e as 70 signed 64-bit digits of weight 2^(32 k - 1127). Add splits m over
 * three digits (each gains less than 2^32, so 2^30 additions are safe between two carry
 * passes, which Add runs by itself); Merge adds two accumulators digit by digit (the MPI
 * reduction is an exact integer sum of the digits). Value() carries the digits into the
 * canonical form (digits 0..68 in [0, 2^32), the sign in the top one), which is unique for
 * a given exact sum, and converts it to a double within 2 ulps of the exact sum: the
 * same bits for the same terms in any order. Non-finite terms are summed apart (inf, NaN), so they
 * give the value IEEE addition gives them in any order.
 *
 * Cost: a few ns per term (its bits read directly); 568 bytes.
 */
#ifndef solt_ExactSum_h
#define solt_ExactSum_h

#include <cmath>
#include <cstdint>
#include <cstring>

namespace solt
{
class ExactSum
{
public:
  static constexpr int Digits = 70;
  static constexpr int Bias = 1127; // digit 0 has weight 2^-Bias (the smallest term: 2^-1074)

  void Add(double x)
  {
    if (!std::isfinite(x))
    {
      this->Special += x;
      return;
    }
    if (x == 0.0)
    {
      return;
    }
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    const int biased = static_cast<int>((bits >> 52) & 0x7FF);
    const std::uint64_t fraction = bits & ((std::uint64_t(1) << 52) - 1);
    // x = +-a 2^e: a the 53-bit significand (52 bits for a subnormal), e = biased - 1075.
    const std::uint64_t a = biased ? fraction | (std::uint64_t(1) << 52) : fraction;
    const int p = (biased ? biased : 1) - 1075 + Bias; // >= 53
    const bool negative = (bits >> 63) != 0;
    const int k = p / 32, shift = p % 32;
    const std::uint64_t mask = 0xFFFFFFFFull;
    const std::uint64_t low = (a & ((std::uint64_t(1) << (32 - shift)) - 1)) << shift;
    const std::uint64_t rest = a >> (32 - shift);
    const std::int64_t d[3] = { static_cast<std::int64_t>(low),
      static_cast<std::int64_t>(rest & mask), static_cast<std::int64_t>(rest >> 32) };
    for (int j = 0; j < 3; ++j)
    {
      this->Digit[k + j] += negative ? -d[j] : d[j];
    }
    if (++this->Pending >= (std::int64_t(1) << 30))
    {
      this->Carry();
    }
  }

  /// Adds other's terms to this sum.
  void Merge(const ExactSum& other)
  {
    ExactSum o = other;
    o.Carry();
    this->Carry();
    for (int k = 0; k < Digits; ++k)
    {
      this->Digit[k] += o.Digit[k];
    }
    this->Special += o.Special;
    this->Carry();
  }

  /// The digits in canonical form (for an exact integer reduction over ranks: the sum of
  /// the canonical digits of up to 2^30 accumulators, then Carry, is the sum's).
  void Carry()
  {
    for (int k = 0; k + 1 < Digits; ++k)
    {
      const std::int64_t low = this->Digit[k] & static_cast<std::int64_t>(0xFFFFFFFF);
      this->Digit[k + 1] += (this->Digit[k] - low) / (std::int64_t(1) << 32);
      this->Digit[k] = low;
    }
    this->Pending = 0;
  }

  double Value() const
  {
    ExactSum c = *this;
    c.Carry();
    // After the carries only the top digit can be negative: a negative sum is converted as
    // the negation of its (positive, canonical) opposite.
    const bool negative = c.Digit[Digits - 1] < 0;
    if (negative)
    {
      for (std::int64_t& d : c.Digit)
      {
        d = -d;
      }
      c.Carry();
    }
    double v = 0.0;
    for (int k = Digits - 1; k >= 0; --k)
    {
      if (c.Digit[k] != 0)
      {
        v += std::ldexp(static_cast<double>(c.Digit[k]), 32 * k - Bias);
      }
    }
    return c.Special == 0.0 ? (negative ? -v : v) : c.Special; // inf, NaN: as IEEE sums
  }

  std::int64_t Digit[Digits] = {};
  double Special = 0.0; ///< the sum of the non-finite terms (0 without any)

private:
  std::int64_t Pending = 0;
};
} // namespace solt

#endif
