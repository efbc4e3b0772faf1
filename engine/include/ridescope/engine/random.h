#pragma once
// Random draws that are the same with every standard library: the 64-bit Mersenne twister's
// output is defined by the standard, std::uniform_int_distribution and std::shuffle are not.

#include <cstdint>
#include <random>

namespace ridescope {

__extension__ using Uint128 = unsigned __int128;  // GCC's and Clang's

// Uniform integers in [0, n), n > 0: a draw r below 2⁶⁴ mod n is drawn again, so that every
// residue is equally likely, and r mod n is the value. For many draws of one n (a bootstrap
// draws n of n, thousands of times) the rejection bound and a reciprocal are computed once,
// and r mod n is taken without a division: with M = ⌊(2¹²⁸ − 1) / n⌋ + 1, r mod n is the
// top 64 bits of ((M · r) mod 2¹²⁸) · n (Lemire, Kaser and Kurz 2019, "Faster remainder by
// direct computation", exact for every 64-bit r with a 128-bit M). Same values as `r % n`.
class UniformBelow {
 public:
  explicit UniformBelow(std::uint64_t n)
      : n_(n), reject_below_((0 - n) % n), reciprocal_(n > 1 ? ~static_cast<Uint128>(0) / n + 1 : 0) {}

  // r mod n.
  std::uint64_t remainder(std::uint64_t r) const {
    if (n_ == 1) return 0;
    const Uint128 low = reciprocal_ * r;  // mod 2¹²⁸
    const Uint128 below = static_cast<Uint128>(static_cast<std::uint64_t>(low)) * n_;
    const Uint128 above = static_cast<Uint128>(static_cast<std::uint64_t>(low >> 64)) * n_;
    return static_cast<std::uint64_t>((above + (below >> 64)) >> 64);
  }

  std::uint64_t operator()(std::mt19937_64& rng) const {
    std::uint64_t r = rng();
    while (r < reject_below_) r = rng();
    return remainder(r);
  }

 private:
  std::uint64_t n_;
  std::uint64_t reject_below_;  // 2⁶⁴ mod n
  Uint128 reciprocal_;
};

// One such draw.
inline std::uint64_t uniformBelow(std::mt19937_64& rng, std::uint64_t n) { return UniformBelow(n)(rng); }

}  // namespace ridescope
