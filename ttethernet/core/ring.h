#pragma once
// A growable FIFO ring buffer. Unlike std::deque it keeps its storage when drained, so a
// queue on the frame path stops allocating once it has reached its working size.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>

namespace tte {

template <typename T>
class ring {
  public:
    bool empty() const { return size_ == 0; }
    std::size_t size() const { return size_; }
    T& front() { return buf_[head_]; }
    const T& front() const { return buf_[head_]; }
    T& back() { return buf_[index(size_ - 1)]; }
    T& operator[](std::size_t i) { return buf_[index(i)]; }
    const T& operator[](std::size_t i) const { return buf_[index(i)]; }

    void push_back(T v) {
        if (size_ == capacity()) grow();
        buf_[index(size_)] = std::move(v);
        ++size_;
    }
    void push_front(T v) {
        if (size_ == capacity()) grow();
        head_ = (head_ - 1) & mask_;
        buf_[head_] = std::move(v);
        ++size_;
    }
    T pop_front() {
        T v = std::move(buf_[head_]);
        buf_[head_] = T{};
        // Drained: start again at the first slot. A queue that holds a frame or two at a
        // time then reuses the same cache line instead of walking its whole buffer (in a
        // large network each new line of a queue was a cache miss at the next push).
        head_ = --size_ == 0 ? 0 : static_cast<std::uint32_t>(index(1));
        return v;
    }
    T pop_back() {
        T v = std::move(back());
        back() = T{};
        if (--size_ == 0) head_ = 0;   // drained: as pop_front
        return v;
    }
    // Removes element i (0 = front), keeping the order of the rest.
    void erase(std::size_t i) {
        for (std::size_t k = i; k + 1 < size_; ++k) (*this)[k] = std::move((*this)[k + 1]);
        pop_back();
    }

  private:
    // The capacity is a power of two (8, then doubling), so wrapping is a mask, not a
    // division: every frame goes through several rings on each hop. 24 bytes: a port holds
    // several rings among the fields it reads for every frame.
    std::size_t capacity() const { return buf_ ? std::size_t{mask_} + 1 : 0; }
    std::size_t index(std::size_t i) const { return (head_ + i) & mask_; }
    void grow() {
        const std::size_t n = buf_ ? capacity() * 2 : 8;
        std::unique_ptr<T[]> bigger(new T[n]);
        for (std::size_t i = 0; i < size_; ++i) bigger[i] = std::move((*this)[i]);
        buf_ = std::move(bigger);
        mask_ = static_cast<std::uint32_t>(n - 1);
        head_ = 0;
    }
    std::unique_ptr<T[]> buf_;
    std::uint32_t mask_ = 0;
    std::uint32_t head_ = 0;
    std::uint32_t size_ = 0;
};

} // namespace tte
