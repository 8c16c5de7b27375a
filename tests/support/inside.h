#pragma once
// Whether an element lives inside an object (an inline slot of a container) or elsewhere
// (heap storage): for the tests of containers with inline storage.
namespace tte::test {

template <typename O, typename T>
bool inside(const O& o, const T* p) {
    const auto* base = reinterpret_cast<const char*>(&o);
    const auto* q = reinterpret_cast<const char*>(p);
    return q >= base && q + sizeof(T) <= base + sizeof(O);
}

} // namespace tte::test
