#include "ui/plot_buffer.hpp"

namespace mm::ui {

PlotBuffer::PlotBuffer(int capacity) : capacity_(capacity), t_(capacity) {
  for (auto& v : v_) v.resize(capacity);
}

void PlotBuffer::push(double t, const std::array<float, kSeriesCount>& values) {
  const int slot = size_ < capacity_ ? (head_ + size_) % capacity_ : head_;
  t_[slot] = t;
  for (int s = 0; s < kSeriesCount; ++s) v_[s][slot] = values[s];
  if (size_ < capacity_) {
    ++size_;
  } else {
    head_ = (head_ + 1) % capacity_;
  }
}

void PlotBuffer::clear() { head_ = size_ = 0; }

}  // namespace mm::ui
