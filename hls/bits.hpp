// Bit-accurate integers for the synthesizable Visualization Unit: a small
// subset of what an HLS tool's arbitrary-width type (ac_int) offers, written
// for this project.
//
//   hls::bits<W, S>    W bits (1..63), signed if S; aliases uintw<W>, sintw<W>
//
// Rules (the ones the VU relies on, all checked by tests/test_hls_bits.cpp):
//  - The value always lies in the type's range: construction and assignment
//    from any integer or any other bits<> wrap modulo 2^W (two's complement
//    for signed types), as a register of W flip-flops does.
//  - + and - return a type wide enough for the exact result: one bit wider
//    than the wider operand (after an unsigned operand gains a bit when mixed
//    with a signed one); - is always signed. * returns W1+W2 bits. & | ^ keep
//    the wider width. So arithmetic never overflows silently; it wraps only
//    where the code assigns to a narrower type, i.e. where a register is.
//  - Comparisons compare values (a signed -1 is less than an unsigned 255,
//    unlike C++'s usual conversions).
//  - slc<W2>(lsb) reads W2 bits starting at lsb, unsigned; set_slc writes
//    them; operator[] reads one bit. Shifts keep the operand's width (bits
//    shifted out are lost, as in a W-bit shifter).
//  - Plain C++ integers mixed into an expression act as bits<32, true>.
//
// Width limit: 63 bits, so that every value is exact in an int64_t; a result
// type wider than that is a compile error, not a silent truncation.
#pragma once
#include <cstdint>
#include <type_traits>

namespace hls {

template <int W, bool S>
class bits;

namespace detail {
template <class T>
struct is_bits : std::false_type {};
template <int W, bool S>
struct is_bits<bits<W, S>> : std::true_type {};

constexpr int imax(int a, int b) { return a > b ? a : b; }

// Result types of binary operators, as the width rules above say.
template <int W1, bool S1, int W2, bool S2>
struct result {
  static constexpr bool s = S1 || S2;
  static constexpr int w1 = W1 + ((s && !S1) ? 1 : 0);  // unsigned operand gains a sign bit
  static constexpr int w2 = W2 + ((s && !S2) ? 1 : 0);
  using plus = bits<imax(w1, w2) + 1, s>;
  using minus = bits<imax(w1, w2) + 1, true>;
  using mult = bits<W1 + W2, s>;
  using logic = bits<imax(w1, w2), s>;
};
}  // namespace detail

template <int W, bool S>
class bits {
  static_assert(W >= 1 && W <= 63, "hls::bits supports 1..63 bits");

 public:
  static constexpr int width = W;
  static constexpr bool is_signed = S;

  constexpr bits() : v_(0) {}
  template <class T, std::enable_if_t<std::is_integral_v<T>, int> = 0>
  constexpr bits(T x) : v_(wrap(static_cast<int64_t>(static_cast<uint64_t>(x)))) {}
  template <int W2, bool S2>
  constexpr bits(const bits<W2, S2>& o) : v_(wrap(o.to_int64())) {}

  // The value, exactly.
  constexpr int64_t to_int64() const { return v_; }
  constexpr uint64_t to_uint64() const { return static_cast<uint64_t>(v_); }
  constexpr uint32_t to_uint() const { return static_cast<uint32_t>(v_); }
  constexpr int32_t to_int() const { return static_cast<int32_t>(v_); }

  // Range of the type.
  static constexpr int64_t min_value() { return S ? -(int64_t(1) << (W - 1)) : 0; }
  static constexpr int64_t max_value() { return S ? (int64_t(1) << (W - 1)) - 1 : (int64_t(1) << W) - 1; }

  // Bit and slice access.
  constexpr bool operator[](int i) const { return ((static_cast<uint64_t>(v_) >> i) & 1u) != 0; }
  template <int W2>
  constexpr bits<W2, false> slc(int lsb) const {
    return bits<W2, false>(static_cast<uint64_t>(v_) >> lsb);
  }
  template <int W2, bool S2>
  constexpr void set_slc(int lsb, const bits<W2, S2>& x) {
    const uint64_t field = ((uint64_t(1) << W2) - 1) << lsb;
    const uint64_t u = (static_cast<uint64_t>(v_) & ~field) | ((x.to_uint64() << lsb) & field);
    v_ = wrap(static_cast<int64_t>(u));
  }
  constexpr void set_bit(int i, bool b) {
    const uint64_t m = uint64_t(1) << i;
    v_ = wrap(static_cast<int64_t>(b ? (static_cast<uint64_t>(v_) | m) : (static_cast<uint64_t>(v_) & ~m)));
  }

  // Shifts keep the width.
  constexpr bits operator<<(int n) const { return bits(static_cast<int64_t>(static_cast<uint64_t>(v_) << n)); }
  constexpr bits operator>>(int n) const { return bits(v_ >> n); }  // arithmetic for signed
  template <int W2>
  constexpr bits operator<<(const bits<W2, false>& n) const { return *this << static_cast<int>(n.to_int64()); }
  template <int W2>
  constexpr bits operator>>(const bits<W2, false>& n) const { return *this >> static_cast<int>(n.to_int64()); }

  constexpr bits operator~() const { return bits(~v_); }
  constexpr bits<(W < 63 ? W + 1 : 63), true> operator-() const {
    static_assert(W < 63, "negation would need 64 bits");
    return bits<W + 1, true>(-v_);
  }
  constexpr bool operator!() const { return v_ == 0; }
  explicit constexpr operator bool() const { return v_ != 0; }

  // Compound assignment: compute at full width, then wrap into this type.
  template <class T>
  constexpr bits& operator+=(const T& o) { return *this = *this + o; }
  template <class T>
  constexpr bits& operator-=(const T& o) { return *this = *this - o; }
  template <class T>
  constexpr bits& operator&=(const T& o) { return *this = *this & o; }
  template <class T>
  constexpr bits& operator|=(const T& o) { return *this = *this | o; }
  constexpr bits& operator<<=(int n) { return *this = *this << n; }
  constexpr bits& operator>>=(int n) { return *this = *this >> n; }

 private:
  static constexpr int64_t wrap(int64_t x) {
    if constexpr (S) {
      return static_cast<int64_t>(static_cast<uint64_t>(x) << (64 - W)) >> (64 - W);
    } else {
      return static_cast<int64_t>(static_cast<uint64_t>(x) & ((uint64_t(1) << W) - 1));
    }
  }
  int64_t v_;
};

template <int W>
using uintw = bits<W, false>;
template <int W>
using sintw = bits<W, true>;

namespace detail {
// A plain integer operand acts as a 32-bit signed value.
template <class T>
constexpr auto lift(const T& x) {
  if constexpr (is_bits<T>::value) {
    return x;
  } else {
    static_assert(std::is_integral_v<T>, "hls::bits mixes only with integers");
    return bits<32, true>(x);
  }
}
template <class A, class B>
constexpr bool one_is_bits = is_bits<A>::value || is_bits<B>::value;
}  // namespace detail

template <int W1, bool S1, int W2, bool S2>
constexpr auto operator+(const bits<W1, S1>& a, const bits<W2, S2>& b) {
  using R = typename detail::result<W1, S1, W2, S2>::plus;
  return R(a.to_int64() + b.to_int64());
}
template <int W1, bool S1, int W2, bool S2>
constexpr auto operator-(const bits<W1, S1>& a, const bits<W2, S2>& b) {
  using R = typename detail::result<W1, S1, W2, S2>::minus;
  return R(a.to_int64() - b.to_int64());
}
template <int W1, bool S1, int W2, bool S2>
constexpr auto operator*(const bits<W1, S1>& a, const bits<W2, S2>& b) {
  using R = typename detail::result<W1, S1, W2, S2>::mult;
  return R(a.to_int64() * b.to_int64());
}
template <int W1, bool S1, int W2, bool S2>
constexpr auto operator&(const bits<W1, S1>& a, const bits<W2, S2>& b) {
  using R = typename detail::result<W1, S1, W2, S2>::logic;
  return R(a.to_int64() & b.to_int64());
}
template <int W1, bool S1, int W2, bool S2>
constexpr auto operator|(const bits<W1, S1>& a, const bits<W2, S2>& b) {
  using R = typename detail::result<W1, S1, W2, S2>::logic;
  return R(a.to_int64() | b.to_int64());
}
template <int W1, bool S1, int W2, bool S2>
constexpr auto operator^(const bits<W1, S1>& a, const bits<W2, S2>& b) {
  using R = typename detail::result<W1, S1, W2, S2>::logic;
  return R(a.to_int64() ^ b.to_int64());
}
template <int W1, bool S1, int W2, bool S2>
constexpr bool operator==(const bits<W1, S1>& a, const bits<W2, S2>& b) { return a.to_int64() == b.to_int64(); }
template <int W1, bool S1, int W2, bool S2>
constexpr bool operator!=(const bits<W1, S1>& a, const bits<W2, S2>& b) { return a.to_int64() != b.to_int64(); }
template <int W1, bool S1, int W2, bool S2>
constexpr bool operator<(const bits<W1, S1>& a, const bits<W2, S2>& b) { return a.to_int64() < b.to_int64(); }
template <int W1, bool S1, int W2, bool S2>
constexpr bool operator<=(const bits<W1, S1>& a, const bits<W2, S2>& b) { return a.to_int64() <= b.to_int64(); }
template <int W1, bool S1, int W2, bool S2>
constexpr bool operator>(const bits<W1, S1>& a, const bits<W2, S2>& b) { return a.to_int64() > b.to_int64(); }
template <int W1, bool S1, int W2, bool S2>
constexpr bool operator>=(const bits<W1, S1>& a, const bits<W2, S2>& b) { return a.to_int64() >= b.to_int64(); }

// Mixed with plain integers: the integer is lifted to bits<32, true>.
#define HLS_BITS_MIXED_OP(op)                                                  \
  template <class A, class B, std::enable_if_t<detail::one_is_bits<A, B> &&    \
                                                   !(detail::is_bits<A>::value && \
                                                     detail::is_bits<B>::value), \
                                               int> = 0>                       \
  constexpr auto operator op(const A& a, const B& b) {                         \
    return detail::lift(a) op detail::lift(b);                                 \
  }
HLS_BITS_MIXED_OP(+)
HLS_BITS_MIXED_OP(-)
HLS_BITS_MIXED_OP(*)
HLS_BITS_MIXED_OP(&)
HLS_BITS_MIXED_OP(|)
HLS_BITS_MIXED_OP(^)
HLS_BITS_MIXED_OP(==)
HLS_BITS_MIXED_OP(!=)
HLS_BITS_MIXED_OP(<)
HLS_BITS_MIXED_OP(<=)
HLS_BITS_MIXED_OP(>)
HLS_BITS_MIXED_OP(>=)
#undef HLS_BITS_MIXED_OP

// Concatenation {hi, lo}: W1+W2 bits, unsigned.
template <int W1, bool S1, int W2, bool S2>
constexpr bits<W1 + W2, false> concat(const bits<W1, S1>& hi, const bits<W2, S2>& lo) {
  return bits<W1 + W2, false>((hi.to_uint64() << W2) | (lo.to_uint64() & ((uint64_t(1) << W2) - 1)));
}

}  // namespace hls
