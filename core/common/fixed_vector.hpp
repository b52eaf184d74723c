// Fixed-capacity vector. VectorBase<T> is capacity-free (like ETL's ivector):
// algorithms take VectorBase<T>& and work with a FixedVector of any capacity.
// Storage is inline; nothing here allocates. Growing past the capacity
// returns Status::kCapacityExceeded and leaves the contents unchanged.
#pragma once

#include <cstddef>
#include <utility>

#include "core/common/assert.hpp"
#include "core/common/status.hpp"

namespace namo::common {

template <class T>
class VectorBase {
 public:
  using value_type = T;
  using iterator = T*;
  using const_iterator = const T*;

  VectorBase(const VectorBase&) = delete;
  VectorBase& operator=(const VectorBase& other) {
    // Contents only; capacity stays. Fails loudly through the hook, then keeps
    // the prefix that fits (defined behaviour).
    if (this != &other) {
      NAMO_ASSERT(other.m_size <= m_capacity);
      const std::size_t n = other.m_size <= m_capacity ? other.m_size : m_capacity;
      for (std::size_t i = 0; i < n; ++i) m_data[i] = other.m_data[i];
      m_size = n;
    }
    return *this;
  }

  [[nodiscard]] std::size_t size() const { return m_size; }
  [[nodiscard]] std::size_t capacity() const { return m_capacity; }
  [[nodiscard]] bool empty() const { return m_size == 0; }
  [[nodiscard]] bool full() const { return m_size == m_capacity; }

  [[nodiscard]] T* data() { return m_data; }
  [[nodiscard]] const T* data() const { return m_data; }
  [[nodiscard]] iterator begin() { return m_data; }
  [[nodiscard]] iterator end() { return m_data + m_size; }
  [[nodiscard]] const_iterator begin() const { return m_data; }
  [[nodiscard]] const_iterator end() const { return m_data + m_size; }

  [[nodiscard]] T& operator[](std::size_t i) {
    NAMO_ASSERT(i < m_size);
    return m_data[i];
  }
  [[nodiscard]] const T& operator[](std::size_t i) const {
    NAMO_ASSERT(i < m_size);
    return m_data[i];
  }
  [[nodiscard]] T& front() { return (*this)[0]; }
  [[nodiscard]] const T& front() const { return (*this)[0]; }
  [[nodiscard]] T& back() { return (*this)[m_size - 1]; }
  [[nodiscard]] const T& back() const { return (*this)[m_size - 1]; }

  [[nodiscard]] Status pushBack(const T& value) {
    if (m_size == m_capacity) return Status::kCapacityExceeded;
    m_data[m_size++] = value;
    return Status::kOk;
  }

  void popBack() {
    NAMO_ASSERT(m_size > 0);
    if (m_size > 0) --m_size;
  }

  void clear() { m_size = 0; }

  // New elements (when growing) are value-initialised.
  [[nodiscard]] Status resize(std::size_t n) {
    if (n > m_capacity) return Status::kCapacityExceeded;
    for (std::size_t i = m_size; i < n; ++i) m_data[i] = T{};
    m_size = n;
    return Status::kOk;
  }

  [[nodiscard]] Status insert(std::size_t index, const T& value) {
    if (index > m_size) return Status::kOutOfRange;
    if (m_size == m_capacity) return Status::kCapacityExceeded;
    for (std::size_t i = m_size; i > index; --i) m_data[i] = std::move(m_data[i - 1]);
    m_data[index] = value;
    ++m_size;
    return Status::kOk;
  }

  // Order-preserving erase.
  [[nodiscard]] Status erase(std::size_t index) {
    if (index >= m_size) return Status::kOutOfRange;
    for (std::size_t i = index + 1; i < m_size; ++i) m_data[i - 1] = std::move(m_data[i]);
    --m_size;
    return Status::kOk;
  }

  [[nodiscard]] Status assign(const T* values, std::size_t count) {
    if (count > m_capacity) return Status::kCapacityExceeded;
    for (std::size_t i = 0; i < count; ++i) m_data[i] = values[i];
    m_size = count;
    return Status::kOk;
  }

 protected:
  VectorBase(T* storage, std::size_t capacity) : m_data(storage), m_size(0), m_capacity(capacity) {}
  ~VectorBase() = default;

 private:
  T* m_data;
  std::size_t m_size;
  std::size_t m_capacity;
};

template <class T, std::size_t N>
class FixedVector : public VectorBase<T> {
  static_assert(N > 0, "FixedVector needs a positive capacity");

 public:
  static constexpr std::size_t kCapacity = N;

  FixedVector() : VectorBase<T>(m_storage, N) {}
  FixedVector(const FixedVector& other) : VectorBase<T>(m_storage, N) { VectorBase<T>::operator=(other); }
  FixedVector& operator=(const FixedVector& other) {
    VectorBase<T>::operator=(other);
    return *this;
  }
  FixedVector& operator=(const VectorBase<T>& other) {
    VectorBase<T>::operator=(other);
    return *this;
  }

 private:
  T m_storage[N];
};

}  // namespace namo::common
