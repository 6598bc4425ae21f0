// ColourTable: per-item colours (per patch, per angular region) seen through one view. The
// solver's state keeps them as a flat std::vector<double>, channel-minor (item i's channel c at
// i * channels + c) with one or three channels, as the scene decides: so msspc moves them as
// plain vectors of doubles and a grey scene carries a third of the bytes. Helpers take the
// view, which knows the channel count, instead of a vector and a count to index with.
#pragma once

#include <cstddef>
#include <type_traits>
#include <vector>

namespace radiosity {

// The channels of one item (as many as its table has): `Value` is double (writable) or const
// double.
template <class Value>
class Colour {
 public:
  explicit Colour(Value* first) : first_(first) {}
  Value& operator[](int channel) const { return first_[channel]; }

 private:
  Value* first_;
};

template <class Value>
class ColourTable {
 public:
  using Vector = std::conditional_t<std::is_const_v<Value>, const std::vector<double>, std::vector<double>>;

  ColourTable(Vector& values, int channels) : values_(values.data()), size_(values.size()), channels_(channels) {}
  // A table written is also one read.
  template <class Other, class = std::enable_if_t<std::is_const_v<Value> && !std::is_const_v<Other>>>
  ColourTable(const ColourTable<Other>& written)
      : values_(written.values()), size_(written.valueCount()), channels_(written.channels()) {}

  Colour<Value> operator[](std::size_t item) const { return Colour<Value>(values_ + item * channels_); }
  std::size_t items() const { return size_ / channels_; }
  int channels() const { return channels_; }
  // Every value, in storage order (item-major), for what treats the channels alike.
  Value* values() const { return values_; }
  std::size_t valueCount() const { return size_; }

 private:
  Value* values_;
  std::size_t size_;
  int channels_;
};

using Colours = ColourTable<double>;             // per-item colours written
using ConstColours = ColourTable<const double>;  // per-item colours read

}  // namespace radiosity
