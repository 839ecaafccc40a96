#include "render/run_deflate.hpp"

#include <zlib.h>

#include <array>
#include <cstring>

namespace mm::render {

namespace {

constexpr std::uint32_t kAdlerMod = 65521;

std::uint32_t reverse_bits(std::uint32_t code, int count) {
  std::uint32_t r = 0;
  for (int i = 0; i < count; ++i) r |= ((code >> i) & 1u) << (count - 1 - i);
  return r;
}

// Huffman codes are sent most significant bit first, the rest of deflate
// least significant first: each code is kept bit-reversed, ready to put.
struct Code {
  std::uint32_t bits = 0;
  int count = 0;
};

struct FixedCodes {
  std::array<Code, 288> symbol;  // literal/length symbols 0 .. 287
  std::array<Code, 259> length;  // copy length 3 .. 258: symbol code + extra bits
  FixedCodes() {
    for (std::uint32_t s = 0; s < 288; ++s) {
      std::uint32_t code = 0;
      int count = 0;
      if (s < 144) {
        code = 0x30 + s, count = 8;
      } else if (s < 256) {
        code = 0x190 + (s - 144), count = 9;
      } else if (s < 280) {
        code = s - 256, count = 7;
      } else {
        code = 0xC0 + (s - 280), count = 8;
      }
      symbol[s] = {reverse_bits(code, count), count};
    }
    // RFC 1951 3.2.5: symbols 257 .. 285, their base lengths and extra bits.
    static constexpr int kBase[29] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                      31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
    static constexpr int kExtra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                       2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
    for (int len = 3; len <= 258; ++len) {
      int i = 28;
      while (kBase[i] > len) --i;
      const Code& sym = symbol[static_cast<size_t>(257 + i)];
      const std::uint32_t extra = static_cast<std::uint32_t>(len - kBase[i]);
      length[static_cast<size_t>(len)] = {sym.bits | (extra << sym.count), sym.count + kExtra[i]};
    }
  }
};

const FixedCodes& codes() {
  static const FixedCodes table;
  return table;
}

// Distance codes are 5 bits: distance 1 is code 0, distance 3 is code 2.
constexpr std::uint32_t kDistance1 = 0;  // reverse_bits(0, 5)
constexpr std::uint32_t kDistance3 = 8;  // reverse_bits(2, 5)

// How many of the bytes p[0, n) equal the bytes `back` before them, word by
// word where it can.
std::size_t run_length(const std::uint8_t* p, std::size_t n, int back) {
  std::size_t k = 0;
  while (k + 8 <= n) {
    std::uint64_t a = 0, b = 0;
    std::memcpy(&a, p + k, 8);
    std::memcpy(&b, p + k - back, 8);
    if (a != b) return k + static_cast<std::size_t>(__builtin_ctzll(a ^ b) / 8);  // little-endian
    k += 8;
  }
  while (k < n && p[k] == p[static_cast<std::ptrdiff_t>(k) - back]) ++k;
  return k;
}

}  // namespace

RunDeflate::RunDeflate(std::uint8_t* out) : start_(out), out_(out) {
  codes();
  *out_++ = 0x78;  // deflate, 32 KiB window
  *out_++ = 0x01;  // fastest; the header's check bits: 0x7801 % 31 == 0
  put_bits(1, 1);  // BFINAL: the only block
  put_bits(1, 2);  // BTYPE 01: fixed Huffman codes
}

void RunDeflate::put_bits(std::uint32_t bits, int count) {
  bits_ |= static_cast<std::uint64_t>(bits) << bit_count_;
  bit_count_ += count;
  if (bit_count_ >= 32) {
    const auto word = static_cast<std::uint32_t>(bits_);
    std::memcpy(out_, &word, 4);  // little-endian: the first bits first
    out_ += 4;
    bits_ >>= 32;
    bit_count_ -= 32;
  }
}

void RunDeflate::literal(std::uint8_t byte) {
  const Code& c = codes().symbol[byte];
  put_bits(c.bits, c.count);
}

void RunDeflate::copy(int length, int distance) {
  const Code& c = codes().length[static_cast<size_t>(length)];
  put_bits(c.bits, c.count);
  put_bits(distance == 1 ? kDistance1 : kDistance3, 5);
}

void RunDeflate::adler(const std::uint8_t* data, std::size_t n) {
  const auto a = static_cast<std::uint32_t>(::adler32(s1_ | (s2_ << 16), data, static_cast<uInt>(n)));
  s1_ = a & 0xFFFFu;
  s2_ = a >> 16;
}

void RunDeflate::add(const std::uint8_t* data, std::size_t n) {
  std::size_t i = 0;
  while (i < n) {
    // A copy may not reach before the stream's first byte.
    const std::size_t longest = n - i < 258 ? n - i : 258;
    if (appended_ + i >= 3) {
      const std::size_t run = run_length(data + i, longest, 3);
      if (run >= 3) {
        copy(static_cast<int>(run), 3);
        i += run;
        continue;
      }
    }
    if (appended_ + i >= 1) {
      const std::size_t run = run_length(data + i, longest, 1);
      if (run >= 3) {
        copy(static_cast<int>(run), 1);
        i += run;
        continue;
      }
    }
    literal(data[i]);
    ++i;
  }
  adler(data, n);
  appended_ += n;
  if (n > 0) last_ = data[n - 1];
}

void RunDeflate::add_zeros(std::size_t n) {
  if (n == 0) return;
  std::size_t left = n;
  if (appended_ == 0 || last_ != 0) {
    literal(0);  // the first zero, which the copies then repeat
    --left;
  }
  while (left >= 3) {
    const std::size_t len = left < 258 ? left : 258;
    // A tail of 1 or 2 after this copy would be literals; split evenly
    // instead so that the last copy keeps its minimum length of 3.
    const std::size_t take = (left - len > 0 && left - len < 3) ? left - 3 : len;
    copy(static_cast<int>(take), 1);
    left -= take;
  }
  while (left-- > 0) literal(0);
  // Zeros leave s1 as it is and add s1 to s2 once per byte.
  s2_ = static_cast<std::uint32_t>((s2_ + (static_cast<std::uint64_t>(s1_) * n) % kAdlerMod) % kAdlerMod);
  appended_ += n;
  last_ = 0;
}

std::size_t RunDeflate::finish() {
  const Code& end = codes().symbol[256];
  put_bits(end.bits, end.count);
  while (bit_count_ > 0) {  // the last bits, padded to a whole byte
    *out_++ = static_cast<std::uint8_t>(bits_);
    bits_ >>= 8;
    bit_count_ = bit_count_ > 8 ? bit_count_ - 8 : 0;
  }
  const std::uint32_t check = (s2_ << 16) | s1_;  // big-endian, RFC 1950
  *out_++ = static_cast<std::uint8_t>(check >> 24);
  *out_++ = static_cast<std::uint8_t>(check >> 16);
  *out_++ = static_cast<std::uint8_t>(check >> 8);
  *out_++ = static_cast<std::uint8_t>(check);
  return static_cast<std::size_t>(out_ - start_);
}

}  // namespace mm::render
