// Messages of one trial keyed by an int64 (an epoch index or a utime), in key order: the assessor's truth and
// solution streams. The subset of std::map the assessor uses (emplace, operator[], find, ordered iteration over
// (key, value) pairs, clear) on a vector, because the streams arrive in key order: an insert is an append (a late
// or reordered message, e.g. under fault injection, is inserted in its place), and a lookup of the newest message
// is one comparison. clear() keeps the slots: the next trial's messages are copy-assigned into them, so the
// vectors inside a message (nav_solution_t's satellite lists) keep their capacity too and a reused series
// allocates nothing once it has held a trial as long.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace sepnav {

template <class T>
class KeyedSeries {
public:
    using value_type = std::pair<int64_t, T>;
    using const_iterator = typename std::vector<value_type>::const_iterator;

    const_iterator begin() const { return slots_.begin(); }
    const_iterator end() const { return slots_.begin() + static_cast<std::ptrdiff_t>(size_); }
    size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }

    // The entry with this key, or end().
    const_iterator find(int64_t key) const
    {
        if (size_ > 0 && slots_[size_ - 1].first == key) return end() - 1;  // the newest: the usual lookup
        const const_iterator it = lower_bound(key);
        return it != end() && it->first == key ? it : end();
    }

    // As std::map::emplace: stores (key, value) unless the key is present; true when stored.
    bool emplace(int64_t key, const T& value)
    {
        const size_t k = position(key);
        if (k < size_ && slots_[k].first == key) return false;
        insert_at(k, key, value);
        return true;
    }

    // As std::map::operator[]: the value of the key, a default T inserted first when absent. The reference is
    // valid until the next insert (a vector's, not a map node's).
    T& operator[](int64_t key)
    {
        const size_t k = position(key);
        if (k == size_ || slots_[k].first != key) insert_at(k, key, T{});
        return slots_[k].second;
    }

    // Empties the series; the slots (and what their values hold) are kept for reuse.
    void clear() { size_ = 0; }

private:
    const_iterator lower_bound(int64_t key) const
    {
        return std::lower_bound(begin(), end(), key, [](const value_type& e, int64_t k) { return e.first < k; });
    }
    // Index of the first entry with a key not below `key` (size_ when all are below: the append).
    size_t position(int64_t key) const
    {
        if (size_ == 0 || slots_[size_ - 1].first < key) return size_;
        return static_cast<size_t>(lower_bound(key) - begin());
    }
    void insert_at(size_t k, int64_t key, const T& value)
    {
        if (size_ == slots_.size()) slots_.emplace_back();
        // The spare slot at size_ moves down to k (a rotation: no value is copied but the new one).
        std::rotate(slots_.begin() + static_cast<std::ptrdiff_t>(k), slots_.begin() + static_cast<std::ptrdiff_t>(size_),
                    slots_.begin() + static_cast<std::ptrdiff_t>(size_) + 1);
        slots_[k].first = key;
        slots_[k].second = value;
        ++size_;
    }

    std::vector<value_type> slots_;  // [0, size_): the entries by key; beyond: spare slots of earlier trials
    size_t size_ = 0;
};

}  // namespace sepnav
