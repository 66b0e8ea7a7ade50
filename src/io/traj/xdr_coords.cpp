// The compressed block stores each atom as three integers (coordinate * precision). An atom is
// either "large" (offset from minint, all three packed into one mixed-radix number of `bitsize`
// bits) or part of a run of "small" atoms, stored as differences to the previous atom in a radix
// magic[smallidx] that adapts up or down by one step after every run. The first small atom of a
// run is swapped with the large one before it (water: O then H H compress better as H O H).
#include "io/traj/xdr_coords.hpp"

#include <cstring>

namespace tessera::io::traj {
namespace {

// Radices of the small differences, each about 2^(1/3) times the one before (format constant).
constexpr std::uint32_t kMagic[] = {
    0,       0,       0,       0,       0,       0,       0,       0,       0,        8,
    10,      12,      16,      20,      25,      32,      40,      50,      64,       80,
    101,     128,     161,     203,     256,     322,     406,     512,     645,      812,
    1024,    1290,    1625,    2048,    2580,    3250,    4096,    5060,    6501,     8192,
    10321,   13003,   16384,   20642,   26007,   32768,   41285,   52015,   65536,    82570,
    104031,  131072,  165140,  208063,  262144,  330280,  416127,  524287,  660561,   832255,
    1048576, 1321122, 1664510, 2097152, 2642245, 3329021, 4194304, 5284491, 6658042,  8388607,
    10568983, 13316085, 16777216};
constexpr int kFirstIdx = 9;
constexpr int kLastIdx = int(sizeof kMagic / sizeof kMagic[0]);

/// MSB-first bit stream; reads of up to 57 bits are one unaligned 8-byte load.
class BitReader {
 public:
  BitReader(const unsigned char* data) : data_(data) {}
  std::uint64_t bits(unsigned n) {  // 1 <= n <= 57
    std::uint64_t w;
    std::memcpy(&w, data_ + (pos_ >> 3), 8);
    w = __builtin_bswap64(w) << (pos_ & 7);
    pos_ += n;
    return w >> (64 - n);
  }
  std::uint64_t pos() const { return pos_; }

 private:
  const unsigned char* data_;
  std::uint64_t pos_ = 0;
};

/// Bit length of a*b*c (the mixed-radix number's width).
unsigned bit_length3(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  unsigned __int128 p = (unsigned __int128)a * b * c;
  unsigned n = 0;
  while (p != 0) { ++n; p >>= 1; }
  return n;
}

unsigned bit_length(std::uint32_t v) {
  unsigned n = 0;
  while (v != 0 && n < 32) { ++n; v >>= 1; }
  return n;
}

/// The packed number: its bytes are sent least significant first, each byte MSB first.
inline unsigned __int128 read_packed_wide(BitReader& br, unsigned nbits) {
  unsigned __int128 v = 0;
  unsigned shift = 0;
  while (nbits >= 8) { v |= (unsigned __int128)br.bits(8) << shift; shift += 8; nbits -= 8; }
  if (nbits) v |= (unsigned __int128)br.bits(nbits) << shift;
  return v;
}

inline std::uint64_t read_packed(BitReader& br, unsigned nbits) {  // nbits <= 64
  unsigned full = nbits >> 3, rem = nbits & 7;
  std::uint64_t v = 0;
  if (full > 7) {  // 64 bits: two halves
    std::uint64_t lo = br.bits(32), hi = br.bits(32);
    v = __builtin_bswap32(std::uint32_t(lo)) | (std::uint64_t(__builtin_bswap32(std::uint32_t(hi))) << 32);
    return v;
  }
  if (full) v = __builtin_bswap64(br.bits(8 * full)) >> (64 - 8 * full);
  if (rem) v |= br.bits(rem) << (8 * full);
  return v;
}

/// Splits a packed number into three digits of radices s[0..2] (s[2] least significant).
inline void unpack3(std::uint64_t v, const std::uint32_t s[3], int out[3]) {
  if (v <= 0xffffffffu) {
    std::uint32_t w = std::uint32_t(v);
    out[2] = int(w % s[2]); w /= s[2];
    out[1] = int(w % s[1]); out[0] = int(w / s[1]);
  } else {
    out[2] = int(v % s[2]); v /= s[2];
    out[1] = int(v % s[1]); out[0] = int(v / s[1]);
  }
}

inline void read_ints(BitReader& br, unsigned nbits, const std::uint32_t s[3], int out[3]) {
  if (nbits <= 64) {
    unpack3(read_packed(br, nbits), s, out);
  } else {
    unsigned __int128 v = read_packed_wide(br, nbits);
    out[2] = int(v % s[2]); v /= s[2];
    out[1] = int(v % s[1]); out[0] = int(std::uint64_t(v / s[1]));
  }
}

// Damaged headers can push sums past INT_MAX; wrap as the hardware does (same instruction, no UB):
// such frames decode to garbage that the finite/box checks downstream may still catch.
inline int wrap_add(int a, int b) { return int(unsigned(a) + unsigned(b)); }

}  // namespace

const char* decode_xtc_coords(const XtcCompressedHeader& h, const unsigned char* data, std::size_t size,
                              std::size_t natoms, float scale, float* out) {
  std::uint32_t sizeint[3];
  unsigned bitsizeint[3] = {0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    if (h.maxint[k] < h.minint[k]) return "maxint below minint";
    sizeint[k] = std::uint32_t(std::int64_t(h.maxint[k]) - h.minint[k] + 1);
  }
  unsigned bitsize = 0;
  if ((sizeint[0] | sizeint[1] | sizeint[2]) > 0xffffffu) {
    for (int k = 0; k < 3; ++k) bitsizeint[k] = bit_length(sizeint[k]);
  } else {
    bitsize = bit_length3(sizeint[0], sizeint[1], sizeint[2]);
  }
  int smallidx = h.smallidx;
  if (smallidx < kFirstIdx || smallidx >= kLastIdx) return "small-difference index out of range";
  int smaller = int(kMagic[smallidx > kFirstIdx ? smallidx - 1 : kFirstIdx]) / 2;
  int smallnum = int(kMagic[smallidx]) / 2;
  std::uint32_t sizesmall[3] = {kMagic[smallidx], kMagic[smallidx], kMagic[smallidx]};

  const std::uint64_t limit_bits = std::uint64_t(size) * 8;
  BitReader br(data);
  const int mx = h.minint[0], my = h.minint[1], mz = h.minint[2];
  std::size_t i = 0;
  int run = 0;  // persists: a cleared flag bit means "same run length as before"
  float* o = out;
  while (i < natoms) {
    int cur[3];
    if (bitsize == 0) {
      cur[0] = int(br.bits(bitsizeint[0]));
      cur[1] = int(br.bits(bitsizeint[1]));
      cur[2] = int(br.bits(bitsizeint[2]));
    } else {
      read_ints(br, bitsize, sizeint, cur);
    }
    ++i;
    cur[0] = wrap_add(cur[0], mx); cur[1] = wrap_add(cur[1], my); cur[2] = wrap_add(cur[2], mz);
    int prev[3] = {cur[0], cur[1], cur[2]};

    int is_smaller = 0;
    if (br.bits(1)) {
      run = int(br.bits(5));
      is_smaller = run % 3;
      run -= is_smaller;
      is_smaller--;
    }
    if (br.pos() > limit_bits) return "compressed data ends early";
    if (run > 0) {
      if (i + std::size_t(run / 3) > natoms) return "run of small differences passes the atom count";
      for (int k = 0; k < run; k += 3) {
        int d[3];
        read_ints(br, unsigned(smallidx), sizesmall, d);
        ++i;
        d[0] = wrap_add(d[0], wrap_add(prev[0], -smallnum));
        d[1] = wrap_add(d[1], wrap_add(prev[1], -smallnum));
        d[2] = wrap_add(d[2], wrap_add(prev[2], -smallnum));
        if (k == 0) {
          // The first small atom was written before the large one: emit it first.
          o[0] = float(d[0]) * scale; o[1] = float(d[1]) * scale; o[2] = float(d[2]) * scale;
          o[3] = float(prev[0]) * scale; o[4] = float(prev[1]) * scale; o[5] = float(prev[2]) * scale;
          o += 6;
        } else {
          o[0] = float(d[0]) * scale; o[1] = float(d[1]) * scale; o[2] = float(d[2]) * scale;
          o += 3;
        }
        prev[0] = d[0]; prev[1] = d[1]; prev[2] = d[2];
      }
      if (br.pos() > limit_bits) return "compressed data ends early";
    } else {
      o[0] = float(cur[0]) * scale; o[1] = float(cur[1]) * scale; o[2] = float(cur[2]) * scale;
      o += 3;
    }
    smallidx += is_smaller;
    if (smallidx < kFirstIdx || smallidx >= kLastIdx) return "small-difference index out of range";
    if (is_smaller < 0) {
      smallnum = smaller;
      smaller = smallidx > kFirstIdx ? int(kMagic[smallidx - 1]) / 2 : 0;
    } else if (is_smaller > 0) {
      smaller = smallnum;
      smallnum = int(kMagic[smallidx]) / 2;
    }
    sizesmall[0] = sizesmall[1] = sizesmall[2] = kMagic[smallidx];
  }
  return nullptr;
}

}  // namespace tessera::io::traj
