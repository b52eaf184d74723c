// Fixed-capacity FIFO ring buffer (e.g. tracker frames, preview samples).
#pragma once

#include <cstddef>

#include "core/common/assert.hpp"
#include "core/common/status.hpp"

namespace namo::common {

template <class T>
class RingBufferBase {
 public:
  RingBufferBase(const RingBufferBase&) = delete;
  RingBufferBase& operator=(const RingBufferBase&) = delete;

  [[nodiscard]] std::size_t size() const { return m_size; }
  [[nodiscard]] std::size_t capacity() const { return m_capacity; }
  [[nodiscard]] bool empty() const { return m_size == 0; }
  [[nodiscard]] bool full() const { return m_size == m_capacity; }
  void clear() {
    m_head = 0;
    m_size = 0;
  }

  // kCapacityExceeded when full; the buffer is unchanged.
  [[nodiscard]] Status push(const T& value) {
    if (m_size == m_capacity) return Status::kCapacityExceeded;
    m_data[(m_head + m_size) % m_capacity] = value;
    ++m_size;
    return Status::kOk;
  }

  // Drops the oldest element when full (streams where the newest matters).
  void pushOverwrite(const T& value) {
    if (m_size == m_capacity) {
      m_head = (m_head + 1) % m_capacity;
      --m_size;
    }
    m_data[(m_head + m_size) % m_capacity] = value;
    ++m_size;
  }

  [[nodiscard]] Status pop(T* out) {
    if (m_size == 0) return Status::kNotFound;
    if (out != nullptr) *out = m_data[m_head];
    m_head = (m_head + 1) % m_capacity;
    --m_size;
    return Status::kOk;
  }

  // i = 0 is the oldest element.
  [[nodiscard]] const T& operator[](std::size_t i) const {
    NAMO_ASSERT(i < m_size);
    return m_data[(m_head + i) % m_capacity];
  }
  [[nodiscard]] T& operator[](std::size_t i) {
    NAMO_ASSERT(i < m_size);
    return m_data[(m_head + i) % m_capacity];
  }

 protected:
  RingBufferBase(T* storage, std::size_t capacity) : m_data(storage), m_capacity(capacity) {}
  ~RingBufferBase() = default;

 private:
  T* m_data;
  std::size_t m_capacity;
  std::size_t m_head = 0;
  std::size_t m_size = 0;
};

template <class T, std::size_t N>
class RingBuffer : public RingBufferBase<T> {
  static_assert(N > 0, "RingBuffer needs a positive capacity");

 public:
  static constexpr std::size_t kCapacity = N;
  RingBuffer() : RingBufferBase<T>(m_storage, N) {}

 private:
  T m_storage[N];
};

}  // namespace namo::common
