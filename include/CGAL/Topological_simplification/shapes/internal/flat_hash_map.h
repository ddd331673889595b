// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A map from 64-bit keys to small values in one open-addressing table
// (linear probing, power-of-two capacity, at most half full): no node per
// element, as std::unordered_map has, for the millions of shared vertices
// of a contour. Only what the contouring needs: find, insert, operator[].

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_FLAT_HASH_MAP_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_FLAT_HASH_MAP_H

#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

template <class Value>
class Flat_hash_map
{
public:
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }

  // The value of `key`, or nullptr.
  const Value* find(std::uint64_t key) const
  {
    if(slots_.empty())
      return nullptr;
    for(std::size_t i = slot(key);; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if(!s.used)
        return nullptr;
      if(s.key == key)
        return &s.value;
    }
  }

  Value* find(std::uint64_t key) { return const_cast<Value*>(static_cast<const Flat_hash_map&>(*this).find(key)); }

  // The value of `key`, value-initialized when new.
  Value& operator[](std::uint64_t key)
  {
    if(2 * (size_ + 1) > slots_.size())
      grow();
    std::size_t i = slot(key);
    for(; slots_[i].used; i = (i + 1) & mask_)
      if(slots_[i].key == key)
        return slots_[i].value;
    slots_[i].used = true;
    slots_[i].key = key;
    slots_[i].value = Value();
    ++size_;
    return slots_[i].value;
  }

  // Inserts (key, value) unless `key` is present.
  void insert(std::uint64_t key, const Value& value)
  {
    const std::size_t before = size_;
    Value& v = (*this)[key];
    if(size_ != before)
      v = value;
  }

private:
  struct Slot
  {
    std::uint64_t key = 0;
    Value value{};
    bool used = false;
  };

  std::size_t slot(std::uint64_t key) const
  {
    // A multiplicative hash (Fibonacci): nearby keys spread over the table.
    return std::size_t((key * 0x9E3779B97F4A7C15ull) >> shift_) & mask_;
  }

  void grow()
  {
    std::vector<Slot> old;
    old.swap(slots_);
    std::size_t capacity = 64;
    while(capacity < 2 * old.size())
      capacity *= 2;
    slots_.assign(capacity, Slot());
    mask_ = capacity - 1;
    shift_ = 64;
    for(std::size_t c = capacity; c > 1; c >>= 1)
      --shift_;
    size_ = 0;
    for(const Slot& s : old)
      if(s.used)
        (*this)[s.key] = s.value;
  }

  std::vector<Slot> slots_;
  std::size_t mask_ = 0, size_ = 0;
  int shift_ = 64;
};

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_FLAT_HASH_MAP_H
