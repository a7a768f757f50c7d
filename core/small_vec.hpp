// A vector with inline, fixed capacity: per-tick messages carry these without heap allocation.
#pragma once

#include <array>
#include <cstddef>
#include <stdexcept>

namespace swarm {

template <class T, std::size_t N>
class SmallVec {
 public:
  SmallVec() = default;
  SmallVec(const SmallVec& o) : size_(o.size_) {
    for (std::size_t i = 0; i < size_; ++i) data_[i] = o.data_[i];
  }
  SmallVec& operator=(const SmallVec& o) {
    size_ = o.size_;
    for (std::size_t i = 0; i < size_; ++i) data_[i] = o.data_[i];
    return *this;
  }

  static constexpr std::size_t capacity() { return N; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  bool full() const { return size_ == N; }
  void clear() { size_ = 0; }
  // Returns false (and keeps the contents) when full: callers decide what to drop.
  bool push_back(const T& v) {
    if (size_ == N) return false;
    data_[size_++] = v;
    return true;
  }
  void pop_back() { --size_; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  T& at(std::size_t i) {
    if (i >= size_) throw std::out_of_range("SmallVec::at");
    return data_[i];
  }
  T* begin() { return data_.data(); }
  T* end() { return data_.data() + size_; }
  const T* begin() const { return data_.data(); }
  const T* end() const { return data_.data() + size_; }
  T& back() { return data_[size_ - 1]; }

 private:
  std::array<T, N> data_;  // not value-initialised: only [0, size_) is ever read
  std::size_t size_ = 0;
};

}  // namespace swarm
