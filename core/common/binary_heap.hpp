// Fixed-capacity binary min-heap for best-first searches.
// Determinism: elements compare by the caller's Less first; elements that Less
// cannot order are popped in insertion order (a sequence number breaks the
// tie), so the pop order never depends on the heap's internal layout.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/common/assert.hpp"
#include "core/common/status.hpp"

namespace namo::common {

template <class T>
struct HeapEntry {
  T value{};
  // Insertion order, the final tie-break. 32 bits keep a lattice open-list
  // entry at 16 bytes; push refuses the 2^32-th insertion since a clear().
  std::uint32_t sequence = 0;
};

// Capacity-free base: algorithms take BinaryHeapBase<T, Less>&.
template <class T, class Less>
class BinaryHeapBase {
 public:
  BinaryHeapBase(const BinaryHeapBase&) = delete;
  BinaryHeapBase& operator=(const BinaryHeapBase&) = delete;

  [[nodiscard]] std::size_t size() const { return m_size; }
  [[nodiscard]] std::size_t capacity() const { return m_capacity; }
  [[nodiscard]] bool empty() const { return m_size == 0; }
  void clear() {
    m_size = 0;
    m_nextSequence = 0;
  }

  [[nodiscard]] Status push(const T& value) {
    if (m_size == m_capacity || m_nextSequence == kLastSequence) return Status::kCapacityExceeded;
    std::size_t i = m_size++;
    m_entries[i] = HeapEntry<T>{value, m_nextSequence++};
    while (i > 0) {
      const std::size_t parent = (i - 1) / 2;
      if (!before(m_entries[i], m_entries[parent])) break;
      swap(i, parent);
      i = parent;
    }
    return Status::kOk;
  }

  [[nodiscard]] const T& top() const {
    NAMO_ASSERT(m_size > 0);
    return m_entries[0].value;
  }

  // Removes the smallest element into *out. kNotFound when empty.
  [[nodiscard]] Status pop(T* out) {
    if (m_size == 0) return Status::kNotFound;
    if (out != nullptr) *out = m_entries[0].value;
    m_entries[0] = m_entries[--m_size];
    std::size_t i = 0;
    for (;;) {
      const std::size_t l = 2 * i + 1;
      const std::size_t r = l + 1;
      std::size_t best = i;
      if (l < m_size && before(m_entries[l], m_entries[best])) best = l;
      if (r < m_size && before(m_entries[r], m_entries[best])) best = r;
      if (best == i) break;
      swap(i, best);
      i = best;
    }
    return Status::kOk;
  }

 protected:
  BinaryHeapBase(HeapEntry<T>* storage, std::size_t capacity)
      : m_entries(storage), m_capacity(capacity) {}
  ~BinaryHeapBase() = default;

 private:
  [[nodiscard]] static bool before(const HeapEntry<T>& a, const HeapEntry<T>& b) {
    const Less less{};
    if (less(a.value, b.value)) return true;
    if (less(b.value, a.value)) return false;
    return a.sequence < b.sequence;
  }
  void swap(std::size_t a, std::size_t b) {
    HeapEntry<T> t = m_entries[a];
    m_entries[a] = m_entries[b];
    m_entries[b] = t;
  }

  static constexpr std::uint32_t kLastSequence = 0xFFFFFFFFu;

  HeapEntry<T>* m_entries;
  std::size_t m_capacity;
  std::size_t m_size = 0;
  std::uint32_t m_nextSequence = 0;
};

template <class T, std::size_t N, class Less>
class BinaryHeap : public BinaryHeapBase<T, Less> {
  static_assert(N > 0, "BinaryHeap needs a positive capacity");

 public:
  static constexpr std::size_t kCapacity = N;
  BinaryHeap() : BinaryHeapBase<T, Less>(m_storage, N) {}

 private:
  HeapEntry<T> m_storage[N];
};

}  // namespace namo::common
