#pragma once
// A growable array whose first N elements live inside the object itself, for small
// trivially copyable elements (a device's heap of pending actions). Why: in a large network
// every separately allocated buffer an event reads is one more cache miss per event; inside
// the owner, the buffer's first lines can be prefetched with the owner's own fields
// (calendar::add_timer's hot range). Past N it moves to heap storage (doubling) and stays
// there. Neither copyable nor movable: it lives inside SystemC modules, which never move.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace tte {

template <typename T, std::uint32_t N>
class inline_vector {
    static_assert(std::is_trivially_copyable_v<T>, "elements move by memcpy");
    static_assert(N > 0, "at least one inline element");

  public:
    inline_vector() = default;
    inline_vector(const inline_vector&) = delete;
    inline_vector& operator=(const inline_vector&) = delete;
    ~inline_vector() {
        if (data_ != inline_) delete[] data_;
    }

    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    std::size_t capacity() const { return capacity_; }
    T* data() { return data_; }
    const T* data() const { return data_; }
    T& operator[](std::size_t i) { return data_[i]; }
    const T& operator[](std::size_t i) const { return data_[i]; }
    T& front() { return data_[0]; }
    const T& front() const { return data_[0]; }
    T* begin() { return data_; }
    T* end() { return data_ + size_; }
    const T* begin() const { return data_; }
    const T* end() const { return data_ + size_; }
    // The inline elements' storage (for a hot range), wherever the elements are now.
    const T* inline_storage() const { return inline_; }
    bool is_inline() const { return data_ == inline_; }

    T& emplace_back() {
        if (size_ == capacity_) grow();
        data_[size_] = T{};
        return data_[size_++];
    }
    void pop_back() { --size_; }

  private:
    void grow() {
        T* bigger = new T[2 * std::size_t{capacity_}];
        std::memcpy(static_cast<void*>(bigger), data_, size_ * sizeof(T));
        if (data_ != inline_) delete[] data_;
        data_ = bigger;
        capacity_ *= 2;
    }

    T* data_ = inline_;
    std::uint32_t size_ = 0;
    std::uint32_t capacity_ = N;
    T inline_[N]{};
};

} // namespace tte
