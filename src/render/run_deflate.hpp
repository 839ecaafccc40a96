// A zlib stream (RFC 1950) of one deflate block with the fixed Huffman codes
// (RFC 1951, 3.2.6) that codes only runs: each byte is either a literal or
// part of a copy from 1 or 3 bytes back. Nothing is searched for and no
// code table is built, so it costs a few word compares per run, which is
// what an Up-filtered flat-shaded frame is made of: rows of zeros (a row as
// the one above) and flat colour (the same RGB triple over and over). Any
// inflater reads it back; it is larger than zlib's output on busy pictures.
#pragma once

#include <cstddef>
#include <cstdint>

namespace mm::render {

class RunDeflate {
 public:
  // Bytes of output that n bytes of input can take at most, the zlib header
  // and trailer included.
  static std::size_t bound(std::size_t n) { return n + n / 8 + 64; }

  // Starts a stream at out, which must hold bound(total input) bytes.
  explicit RunDeflate(std::uint8_t* out);

  // Appends data[0, n) to the stream. The 3 bytes before data must be the
  // last 3 bytes appended (any value before the first 3): copies reach back
  // into them.
  void add(const std::uint8_t* data, std::size_t n);
  // Appends n zero bytes, as add() of a zero buffer would.
  void add_zeros(std::size_t n);
  // Ends the block and appends the Adler-32 of the input; returns the
  // stream's length in bytes.
  std::size_t finish();

 private:
  void put_bits(std::uint32_t bits, int count);
  void literal(std::uint8_t byte);
  void copy(int length, int distance);  // length 3 .. 258, distance 1 or 3
  void adler(const std::uint8_t* data, std::size_t n);

  std::uint8_t* start_;
  std::uint8_t* out_;
  std::uint64_t bits_ = 0;  // pending bits, LSB first
  int bit_count_ = 0;
  std::uint32_t s1_ = 1, s2_ = 0;  // Adler-32 sums
  std::size_t appended_ = 0;       // input bytes so far
  std::uint8_t last_ = 0;          // the last input byte (for add_zeros)
};

}  // namespace mm::render
