#pragma once
/// \file lanes.hpp  W doubles handled as one value (GCC/Clang vector extension), and the few
///                  functions the kernels need on such packs and on plain doubles alike.
///
/// Why: the hot kernels (the Jacobian, the characteristic frame, the limiter, the block Thomas
/// recursion) are chains of dependent divisions and square roots per face or line. Written once
/// for an arithmetic type T, the same code runs on one double or on W independent faces/lines,
/// one per lane; arithmetic between a pack and a double broadcasts the double.

#include <cmath>
#include <cstddef>
#include <cstring>
#include <type_traits>
#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace tdflutter {

/// W doubles in one vector register: arithmetic and comparisons are element-wise.
template <int W>
struct lane_pack {
  using type __attribute__((vector_size(sizeof(double) * W))) = double;
};
template <int W>
using lanes_t = typename lane_pack<W>::type;

namespace lanes {

/// Lanes in T: 1 for a double.
template <class T>
inline constexpr int width = std::is_floating_point_v<T> ? 1 : static_cast<int>(sizeof(T) / sizeof(double));

/// W doubles from p (no alignment needed) into a pack.
template <int W>
[[nodiscard]] inline lanes_t<W> load(const double* p) {
  lanes_t<W> v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <int W>
inline void store(double* p, lanes_t<W> v) {
  std::memcpy(p, &v, sizeof v);
}

/// W doubles p[first … first + W − 1] with the indices clamped to 0 … n − 1 (a group that
/// overhangs the end of a line repeats its last entry).
template <int W>
[[nodiscard]] inline lanes_t<W> load_clamped(const double* p, int first, int n) {
  if (first >= 0 && first + W <= n) return load<W>(p + first);
  lanes_t<W> v;
  for (int w = 0; w < W; ++w) v[w] = p[first + w < 0 ? 0 : (first + w >= n ? n - 1 : first + w)];
  return v;
}

namespace detail {
#if defined(__GNUC__) && !defined(__clang__)
using permutation = long __attribute__((vector_size(64)));
/// Interleave the four-lane halves' lanes (0 4 1 5 …) / keep the halves together (0–3, 8–11 …):
/// applied one after the other to pairs of registers, they transpose 8 × 4 ↔ 4 × 8.
inline constexpr permutation interleave_low = {0, 4, 8, 12, 1, 5, 9, 13}, interleave_high = {2, 6, 10, 14, 3, 7, 11, 15};
inline constexpr permutation halves_low = {0, 1, 2, 3, 8, 9, 10, 11}, halves_high = {4, 5, 6, 7, 12, 13, 14, 15};
/// y = the second-stage permutes (s2) of the first-stage permutes (s1) of (x0, x1) and (x2, x3).
[[gnu::always_inline]] inline void permute_twice(const lanes_t<8> (&x)[4], permutation s1a, permutation s1b,
                                                 permutation s2a, permutation s2b, lanes_t<8> (&y)[4]) {
  const lanes_t<8> a0 = __builtin_shuffle(x[0], x[1], s1a), a1 = __builtin_shuffle(x[2], x[3], s1a);
  const lanes_t<8> b0 = __builtin_shuffle(x[0], x[1], s1b), b1 = __builtin_shuffle(x[2], x[3], s1b);
  y[0] = __builtin_shuffle(a0, a1, s2a), y[1] = __builtin_shuffle(a0, a1, s2b);
  y[2] = __builtin_shuffle(b0, b1, s2a), y[3] = __builtin_shuffle(b0, b1, s2b);
}
#endif
/// Eight records of four doubles, two per register (r[m] = records 2m and 2m + 1), transposed
/// into four packs of eight (out[a][w] = component a of record w) by eight two-register
/// permutes; and back. g++ does not find this itself once the copy is inlined into a kernel.
[[gnu::always_inline]] inline void transpose_4x8(const lanes_t<8> (&r)[4], lanes_t<8> (&out)[4]) {
#if defined(__GNUC__) && !defined(__clang__)
  permute_twice(r, interleave_low, interleave_high, halves_low, halves_high, out);
#else
  for (int w = 0; w < 8; ++w)
    for (int a = 0; a < 4; ++a) out[a][w] = r[w / 2][4 * (w % 2) + a];
#endif
}
[[gnu::always_inline]] inline void transpose_8x4(const lanes_t<8> (&in)[4], lanes_t<8> (&r)[4]) {
#if defined(__GNUC__) && !defined(__clang__)
  permute_twice(in, halves_low, halves_high, interleave_low, interleave_high, r);
#else
  for (int w = 0; w < 8; ++w)
    for (int a = 0; a < 4; ++a) r[w / 2][4 * (w % 2) + a] = in[a][w];
#endif
}
/// Two four-lane packs as one eight-lane register, and back: in registers, where a copy through
/// memory (two 32-byte stores read as one 64-byte load) stalls store forwarding. Templates, so
/// that a unit built without AVX never defines a function passing such packs (-Wpsabi).
template <int W>
[[nodiscard]] inline lanes_t<2 * W> join(lanes_t<W> low, lanes_t<W> high) {
  static_assert(W == 4, "join: four-lane halves");
#if defined(__clang__) || __GNUC__ >= 12
  return __builtin_shufflevector(low, high, 0, 1, 2, 3, 4, 5, 6, 7);
#else
  lanes_t<2 * W> v;
  for (int w = 0; w < W; ++w) v[w] = low[w], v[w + W] = high[w];
  return v;
#endif
}
template <int W>
[[nodiscard]] inline lanes_t<W / 2> half(lanes_t<W> v, int which) {
  static_assert(W == 8, "half: of eight lanes");
#if defined(__clang__) || __GNUC__ >= 12
  return which == 0 ? __builtin_shufflevector(v, v, 0, 1, 2, 3) : __builtin_shufflevector(v, v, 4, 5, 6, 7);
#else
  lanes_t<W / 2> h;
  for (int w = 0; w < W / 2; ++w) h[w] = v[W / 2 * which + w];
  return h;
#endif
}
}  // namespace detail

/// W consecutive records of N doubles (an array of states) from p into N packs, lane w holding
/// record w: out[a][w] = p[N w + a].
template <int W, int N>
[[gnu::always_inline]] inline void load_records(const double* p, lanes_t<W> (&out)[N]) {
  if constexpr (W == 8 && N == 4) {
    lanes_t<8> r[4];
    for (int m = 0; m < 4; ++m) r[m] = load<8>(p + 8 * m);
    detail::transpose_4x8(r, out);
  } else {
    double t[W * N];
    std::memcpy(t, p, sizeof t);
    for (int w = 0; w < W; ++w)
      for (int a = 0; a < N; ++a) out[a][w] = t[N * w + a];
  }
}
/// The same for records first … first + W − 1 of 0 … n − 1, clamped as load_clamped.
template <int W, int N>
[[gnu::always_inline]] inline void load_records_clamped(const double* p, int first, int n, lanes_t<W> (&out)[N]) {
  if (first >= 0 && first + W <= n) return load_records<W, N>(p + static_cast<std::ptrdiff_t>(N) * first, out);
  for (int w = 0; w < W; ++w) {
    const int k = first + w < 0 ? 0 : (first + w >= n ? n - 1 : first + w);
    for (int a = 0; a < N; ++a) out[a][w] = p[static_cast<std::ptrdiff_t>(N) * k + a];
  }
}
/// The first `count` lanes of N packs into records: p[N w + a] = in[a][w], w < count.
template <int W, int N>
[[gnu::always_inline]] inline void store_records(double* p, const lanes_t<W> (&in)[N], int count = W) {
  if constexpr (W == 8 && N == 4) {
    if (count >= W) {
      lanes_t<8> r[4];
      detail::transpose_8x4(in, r);
      for (int m = 0; m < 4; ++m) store<8>(p + 8 * m, r[m]);
      return;
    }
  }
  double t[W * N];
  for (int w = 0; w < W; ++w)
    for (int a = 0; a < N; ++a) t[N * w + a] = in[a][w];
  std::memcpy(p, t, sizeof(double) * static_cast<std::size_t>(N * (count < W ? count : W)));
}

/// Records p + N·s·w (s in records), w = 0 … count − 1, into N packs; lanes from count on repeat
/// the last record. With s = 1 and a full group this is load_records; otherwise each record is
/// copied whole and the copy transposed the same way.
template <int W, int N>
[[gnu::always_inline]] inline void load_records_strided(const double* p, std::ptrdiff_t s, int count, lanes_t<W> (&out)[N]) {
  if (s == 1 && count == W) return load_records<W, N>(p, out);
  const auto at = [&](int w) { return p + N * s * (w < count ? w : count - 1); };
  if constexpr (W == 8 && N == 4) {
    lanes_t<8> r[4];  // two records per register, then the same permutes
    for (int m = 0; m < 4; ++m) r[m] = detail::join<4>(load<4>(at(2 * m)), load<4>(at(2 * m + 1)));
    detail::transpose_4x8(r, out);
  } else {
    double t[W * N];
    for (int w = 0; w < W; ++w) std::memcpy(t + N * w, at(w), sizeof(double) * N);
    for (int w = 0; w < W; ++w)
      for (int a = 0; a < N; ++a) out[a][w] = t[N * w + a];
  }
}
/// p[s·w], w = 0 … count − 1, lanes from count on repeating the last.
template <int W>
[[nodiscard]] inline lanes_t<W> load_strided(const double* p, std::ptrdiff_t s, int count) {
  if (s == 1 && count == W) return load<W>(p);
  lanes_t<W> v;
  for (int w = 0; w < W; ++w) v[w] = p[s * (w < count ? w : count - 1)];
  return v;
}
/// Eight consecutive doubles from each of eight rows s apart (rows from count on repeating the
/// last) as eight packs, one per column: out[k][w] = p[s·w + k]. Eight loads and an 8 × 8
/// transpose in 24 two-register permutes, where eight packs of load_strided are 64 broadcasts.
/// A template (W = 8 only), as join and half are, for units built without AVX-512 (-Wpsabi).
template <int W>
[[gnu::always_inline]] inline void load_columns(const double* p, std::ptrdiff_t s, int count, lanes_t<W>* out) {
  static_assert(W == 8, "load_columns: an 8 x 8 transpose");
  lanes_t<8> r[8];
  for (int w = 0; w < 8; ++w) r[w] = load<8>(p + s * (w < count ? w : count - 1));
#if defined(__GNUC__) && !defined(__clang__)
  using detail::permutation;
  constexpr permutation pairs_low = {0, 8, 2, 10, 4, 12, 6, 14}, pairs_high = {1, 9, 3, 11, 5, 13, 7, 15};
  constexpr permutation quads_low = {0, 1, 8, 9, 4, 5, 12, 13}, quads_high = {2, 3, 10, 11, 6, 7, 14, 15};
  constexpr permutation halves_low = {0, 1, 2, 3, 8, 9, 10, 11}, halves_high = {4, 5, 6, 7, 12, 13, 14, 15};
  lanes_t<8> t[8], u[8];
  // t[w], t[w + 1]: the even and the odd columns of rows w and w + 1, interleaved.
  for (int w = 0; w < 8; w += 2) {
    t[w] = __builtin_shuffle(r[w], r[w + 1], pairs_low);
    t[w + 1] = __builtin_shuffle(r[w], r[w + 1], pairs_high);
  }
  // u[4h + c]: columns c and c + 4 (c = 0 … 3) of rows 4h … 4h + 3.
  for (int h = 0; h < 2; ++h) {
    const lanes_t<8>* x = t + 4 * h;
    u[4 * h + 0] = __builtin_shuffle(x[0], x[2], quads_low), u[4 * h + 2] = __builtin_shuffle(x[0], x[2], quads_high);
    u[4 * h + 1] = __builtin_shuffle(x[1], x[3], quads_low), u[4 * h + 3] = __builtin_shuffle(x[1], x[3], quads_high);
  }
  for (int c = 0; c < 4; ++c) {
    out[c] = __builtin_shuffle(u[c], u[4 + c], halves_low);
    out[c + 4] = __builtin_shuffle(u[c], u[4 + c], halves_high);
  }
#else
  for (int k = 0; k < 8; ++k)
    for (int w = 0; w < 8; ++w) out[k][w] = r[w][k];
#endif
}
/// The first `count` lanes of N packs into the records p + N·s·w.
template <int W, int N>
[[gnu::always_inline]] inline void store_records_strided(double* p, std::ptrdiff_t s, const lanes_t<W> (&in)[N], int count) {
  if (s == 1) return store_records<W, N>(p, in, count);
  if constexpr (W == 8 && N == 4) {
    lanes_t<8> r[4];
    detail::transpose_8x4(in, r);
    for (int w = 0; w < count; ++w) store<4>(p + N * s * w, detail::half<8>(r[w / 2], w % 2));
    return;
  }
  double t[W * N];
  for (int w = 0; w < W; ++w)
    for (int a = 0; a < N; ++a) t[N * w + a] = in[a][w];
  for (int w = 0; w < count; ++w) std::memcpy(p + N * s * w, t + N * w, sizeof(double) * N);
}

/// Requests the cache lines of the records of N doubles p + N·s·w, w = 0 … count − 1, for a
/// strided load to come: lanes ni nodes apart are a stream per lane, more streams than the
/// hardware prefetchers follow when a sweep reads several fields.
template <int N>
inline void prefetch_strided(const double* p, std::ptrdiff_t s, int count) {
  for (int w = 0; w < count; ++w) __builtin_prefetch(p + N * s * w);
}

/// The first `count` lanes of v into p.
template <int W>
inline void store_first(double* p, lanes_t<W> v, int count) {
  if (count >= W) return store<W>(p, v);
  for (int w = 0; w < count; ++w) p[w] = v[w];
}

/// √v lane by lane. GCC does not vectorize std::sqrt over a pack's lanes (errno), so the
/// packs that fill a register use the instruction directly.
template <class T>
[[nodiscard]] inline T sqrt(T v) {
  if constexpr (std::is_floating_point_v<T>) {
    return std::sqrt(v);
  } else {
#if defined(__AVX512F__)
    if constexpr (sizeof(T) == 64) return reinterpret_cast<T>(_mm512_sqrt_pd(reinterpret_cast<__m512d>(v)));
#endif
#if defined(__AVX__)
    if constexpr (sizeof(T) == 32) return reinterpret_cast<T>(_mm256_sqrt_pd(reinterpret_cast<__m256d>(v)));
#endif
#if defined(__SSE2__)
    if constexpr (sizeof(T) == 16) return reinterpret_cast<T>(_mm_sqrt_pd(reinterpret_cast<__m128d>(v)));
#endif
    T r;
    for (int w = 0; w < width<T>; ++w) r[w] = std::sqrt(v[w]);
    return r;
  }
}

/// |v| lane by lane.
template <class T>
[[nodiscard]] inline T abs(T v) {
  if constexpr (std::is_floating_point_v<T>)
    return std::abs(v);
  else
    return v < 0.0 ? -v : v;
}

/// std::max(a, b) lane by lane (b where a < b, else a: the same choice for equal or NaN values).
template <class T>
[[nodiscard]] inline T max(T a, T b) {
  return a < b ? b : a;  // a vector condition selects lane by lane
}

}  // namespace lanes
}  // namespace tdflutter
