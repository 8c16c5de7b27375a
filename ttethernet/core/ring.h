#pragma once
// A growable FIFO ring buffer. Unlike std::deque it keeps its storage when drained, so a
// queue on the frame path stops allocating once it has reached its working size; it may
// hold its first few slots inline (see ring below).
#include <cstddef>
#include <cstdint>
#include <utility>

namespace tte {

namespace detail {
// A ring's slots inside the ring itself (Inline > 0), and the heap storage it had before it
// last drained (kept for the next burst, so that it allocates no more than a plain ring).
template <typename T, std::uint32_t Inline>
struct ring_inline {
    T* data() { return slots; }
    const T* data() const { return slots; }
    T* spare = nullptr;   // its mask: ring::spare_mask_
    T slots[Inline];
};
template <typename T>
struct ring_inline<T, 0> {
    T* data() { return nullptr; }
    const T* data() const { return nullptr; }
};
} // namespace detail

// `Inline` (a power of two, or 0): that many slots live inside the ring. A queue that holds a
// frame or two at a time (a link's frames in flight, a port's queues) then reads its entries
// from the cache lines of its owner, which a visit reads anyway, instead of from storage of
// its own: in a large network every such separate line was one more cache miss per frame.
// Beyond that it moves to heap storage, and back into its own slots when drained.
template <typename T, std::uint32_t Inline = 0>
class ring {
    static_assert((Inline & (Inline - 1)) == 0, "the inline capacity is a power of two");

  public:
    // (buf_ is set in the body: the inline slots exist only once the members are built.)
    ring() { use_own_slots(); }
    ring(const ring&) = delete;
    ring& operator=(const ring&) = delete;
    ring(ring&& o) noexcept {
        use_own_slots();
        take(o);
    }
    ring& operator=(ring&& o) noexcept {
        if (this != &o) {
            release();
            take(o);
        }
        return *this;
    }
    ~ring() { release(); }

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
        if (--size_ == 0) drained();
        else head_ = static_cast<std::uint32_t>(index(1));
        return v;
    }
    T pop_back() {
        T v = std::move(back());
        back() = T{};
        if (--size_ == 0) drained();   // as pop_front
        return v;
    }
    // Removes element i (0 = front), keeping the order of the rest.
    void erase(std::size_t i) {
        for (std::size_t k = i; k + 1 < size_; ++k) (*this)[k] = std::move((*this)[k + 1]);
        pop_back();
    }

  private:
    // The capacity is a power of two (8, then doubling, or Inline), so wrapping is a mask,
    // not a division: every frame goes through several rings on each hop. A plain ring is
    // 24 bytes, an inline one 32 plus its slots: a port holds several rings among the fields
    // it reads for every frame.
    std::size_t capacity() const { return buf_ ? std::size_t{mask_} + 1 : 0; }
    std::size_t index(std::size_t i) const { return (head_ + i) & mask_; }
    bool on_heap() const { return buf_ != nullptr && buf_ != local_.data(); }
    void drained() {
        head_ = 0;
        if constexpr (Inline > 0) {
            if (!on_heap()) return;
            local_.spare = buf_;   // (no spare is kept while on the heap: grow() took it)
            spare_mask_ = mask_;
            use_own_slots();
        }
    }
    // The ring's own storage: its inline slots, or none yet for a plain ring.
    void use_own_slots() {
        buf_ = local_.data();
        mask_ = Inline > 0 ? Inline - 1 : 0;
    }
    void grow() {
        T* bigger;
        std::uint32_t mask;
        if (Inline > 0 && !on_heap() && local_spare() != nullptr) {
            // Full inline slots and the storage of an earlier burst (8 slots or more): no
            // allocation.
            bigger = local_spare();
            mask = spare_mask_;
            set_spare(nullptr, 0);
        } else {
            const std::size_t n = capacity() * 2 < 8 ? 8 : capacity() * 2;
            bigger = new T[n];
            mask = static_cast<std::uint32_t>(n - 1);
        }
        for (std::size_t i = 0; i < size_; ++i) bigger[i] = std::move((*this)[i]);
        if (on_heap()) delete[] buf_;
        else
            for (std::size_t i = 0; i < capacity(); ++i) buf_[i] = T{};   // the inline slots: emptied
        buf_ = bigger;
        mask_ = mask;
        head_ = 0;
    }
    T* local_spare() {
        if constexpr (Inline > 0) return local_.spare;
        return nullptr;
    }
    void set_spare(T* spare, std::uint32_t mask) {
        if constexpr (Inline > 0) local_.spare = spare;
        spare_mask_ = mask;
    }
    void release() {
        if (on_heap()) delete[] buf_;
        delete[] local_spare();
        use_own_slots();
        head_ = size_ = 0;
        set_spare(nullptr, 0);
    }
    // o's contents into this (empty) ring; o is left empty.
    void take(ring& o) {
        if (o.on_heap()) {
            buf_ = o.buf_;
            mask_ = o.mask_;
            head_ = o.head_;
            size_ = o.size_;
            o.use_own_slots();
        } else {
            for (std::size_t i = 0; i < o.size_; ++i) buf_[i] = std::move(o[i]);
            for (std::size_t i = 0; i < o.capacity(); ++i) o.buf_[i] = T{};
            size_ = o.size_;
        }
        o.head_ = o.size_ = 0;
        set_spare(o.local_spare(), o.spare_mask_);
        o.set_spare(nullptr, 0);
    }

    T* buf_ = nullptr;   // the inline slots, heap storage, or none yet (a plain ring)
    std::uint32_t mask_ = 0;
    std::uint32_t head_ = 0;
    std::uint32_t size_ = 0;
    std::uint32_t spare_mask_ = 0;   // in the padding of a plain ring
    [[no_unique_address]] detail::ring_inline<T, Inline> local_;
};

} // namespace tte
