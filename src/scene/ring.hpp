// A fixed-capacity ring buffer: storage is allocated once, up front, and a
// push over capacity drops the oldest element. Indexing is oldest first.
#pragma once

#include <cstddef>
#include <vector>

namespace mm::scene {

template <class T>
class Ring {
 public:
  explicit Ring(std::size_t capacity = 0) : buf_(capacity) {}

  void push(const T& v) {
    if (buf_.empty()) return;
    buf_[(head_ + size_) % buf_.size()] = v;
    if (size_ < buf_.size()) {
      ++size_;
    } else {
      head_ = (head_ + 1) % buf_.size();
    }
  }
  void clear() { head_ = size_ = 0; }

  std::size_t size() const { return size_; }
  std::size_t capacity() const { return buf_.size(); }
  bool empty() const { return size_ == 0; }
  // i = 0 is the oldest element, size() - 1 the newest.
  const T& operator[](std::size_t i) const { return buf_[(head_ + i) % buf_.size()]; }
  const T& back() const { return (*this)[size_ - 1]; }

 private:
  std::vector<T> buf_;
  std::size_t head_ = 0;  // index of the oldest element
  std::size_t size_ = 0;
};

}  // namespace mm::scene
