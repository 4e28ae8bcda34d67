#pragma once
// A heap array of trivially copyable values that does not initialise what it allocates:
// point columns are filled by readers straight after allocation, so zero-filling 20 M entries
// first would only double the page faults.

#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <type_traits>

namespace trestle
{

template <class T>
class Array
{
  static_assert(std::is_trivially_copyable_v<T>, "Array holds plain values only");

public:
  Array() = default;
  explicit Array(std::size_t n) { allocate(n); }
  Array(std::size_t n, const T& value)
  {
    allocate(n);
    fill(value);
  }
  Array(const Array& other)
  {
    allocate(other.size_);
    if (size_)
      std::memcpy(data_.get(), other.data_.get(), size_ * sizeof(T));
  }
  Array& operator=(const Array& other)
  {
    if (this != &other)
    {
      Array copy(other);
      *this = std::move(copy);
    }
    return *this;
  }
  Array(Array&& other) noexcept
    : data_(std::move(other.data_))
    , size_(other.size_)
    , capacity_(other.capacity_)
  {
    other.size_ = other.capacity_ = 0;
  }
  Array& operator=(Array&& other) noexcept
  {
    data_ = std::move(other.data_);
    size_ = other.size_;
    capacity_ = other.capacity_;
    other.size_ = other.capacity_ = 0;
    return *this;
  }

  /// Resizes, keeping the first min(old, n) values; new values are uninitialised.
  void resize(std::size_t n)
  {
    if (n <= capacity_)
    {
      size_ = n;
      return;
    }
    Array bigger(n);
    if (size_)
      std::memcpy(bigger.data_.get(), data_.get(), size_ * sizeof(T));
    *this = std::move(bigger);
  }
  /// Drops the storage.
  void clear() noexcept
  {
    data_.reset();
    size_ = capacity_ = 0;
  }
  void fill(const T& value)
  {
    for (std::size_t i = 0; i < size_; ++i)
      data_[i] = value;
  }

  std::size_t size() const noexcept { return size_; }
  bool empty() const noexcept { return size_ == 0; }
  std::size_t bytes() const noexcept { return size_ * sizeof(T); }
  T* data() noexcept { return data_.get(); }
  const T* data() const noexcept { return data_.get(); }
  T* begin() noexcept { return data_.get(); }
  T* end() noexcept { return data_.get() + size_; }
  const T* begin() const noexcept { return data_.get(); }
  const T* end() const noexcept { return data_.get() + size_; }
  T& operator[](std::size_t i) noexcept { return data_[i]; }
  const T& operator[](std::size_t i) const noexcept { return data_[i]; }

private:
  struct Free
  {
    void operator()(T* p) const noexcept { std::free(p); }
  };

  void allocate(std::size_t n)
  {
    if (n == 0)
      return;
    constexpr std::size_t kAlign = 64;
    std::size_t bytes = ((n * sizeof(T) + kAlign - 1) / kAlign) * kAlign;
    void* p = std::aligned_alloc(kAlign, bytes);
    if (!p)
      throw std::bad_alloc();
    data_.reset(static_cast<T*>(p));
    size_ = capacity_ = n;
  }

  std::unique_ptr<T[], Free> data_;
  std::size_t size_ = 0;
  std::size_t capacity_ = 0;
};

} // namespace trestle
