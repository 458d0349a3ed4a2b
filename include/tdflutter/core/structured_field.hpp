#pragma once
/// \file structured_field.hpp  A value per node of an ni × nj structured grid, i fastest.

#include <cstddef>
#include <vector>

#include "tdflutter/core/error.hpp"

namespace tdflutter {

/// Contiguous storage of one T per grid node; (i, j) maps to i + ni·j so that ξ-lines are
/// contiguous and η-lines have stride ni. Sized once; the time loop never resizes it.
template <class T>
class structured_field {
 public:
  structured_field() = default;
  structured_field(int ni, int nj, const T& value = T{}) { resize(ni, nj, value); }

  void resize(int ni, int nj, const T& value = T{}) {
    if (ni < 1 || nj < 1) throw invalid_input("structured_field: size must be positive");
    ni_ = ni;
    nj_ = nj;
    data_.assign(static_cast<std::size_t>(ni) * static_cast<std::size_t>(nj), value);
  }
  void fill(const T& value) { std::fill(data_.begin(), data_.end(), value); }

  [[nodiscard]] int ni() const { return ni_; }
  [[nodiscard]] int nj() const { return nj_; }
  [[nodiscard]] std::size_t size() const { return data_.size(); }
  [[nodiscard]] std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(i) + static_cast<std::size_t>(ni_) * static_cast<std::size_t>(j);
  }

  T& operator()(int i, int j) { return data_[index(i, j)]; }
  const T& operator()(int i, int j) const { return data_[index(i, j)]; }
  T& operator[](std::size_t k) { return data_[k]; }
  const T& operator[](std::size_t k) const { return data_[k]; }

  T* data() { return data_.data(); }
  const T* data() const { return data_.data(); }
  auto begin() { return data_.begin(); }
  auto end() { return data_.end(); }
  auto begin() const { return data_.begin(); }
  auto end() const { return data_.end(); }

 private:
  int ni_ = 0;
  int nj_ = 0;
  std::vector<T> data_;
};

}  // namespace tdflutter
