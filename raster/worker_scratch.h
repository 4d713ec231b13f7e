// The scratch a tile program keeps from tile to tile, one set per worker thread, owned by the
// executor that runs the tiles (and by the contended mode's driver for its shares): a tile's
// buffers allocated per tile cost page faults that showed up as a third of frame time, so each
// worker keeps one buffer of each kind. Safe because a tile runs on one worker from start to
// end and starts no nested parallel work that could interleave another tile on it.
//
// A slot also measures what the frame used: after each tile, the bytes of every buffer a
// program asked for since the frame began, sizeof(T) or, for a type with `heapBytes()`, the
// bytes its vectors hold (their size, not their capacity: what this tile needed, not what an
// earlier, larger one left allocated), and the frame's peak of that sum. That is each
// strategy's tile memory, measured rather than modelled.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace oitref {

// The bytes the vectors hold, for a scratch type's heapBytes().
template <class... V> std::size_t vectorBytes(const V&... v) {
    return (std::size_t(0) + ... + (v.size() * sizeof(typename V::value_type)));
}

class ScratchSlot {
public:
    // This worker's T, default-constructed on first use; counted in this frame's bytes.
    template <class T> T& get() {
        for (Entry& e : entries_)
            if (e.type == typeKey<T>()) {
                e.frame = frame_;
                return *static_cast<T*>(e.object.get());
            }
        entries_.push_back(Entry{typeKey<T>(),
                                 Object(new T(), [](void* p) { delete static_cast<T*>(p); }),
                                 &bytesOf<T>, frame_});
        return *static_cast<T*>(entries_.back().object.get());
    }

    void beginFrame(std::uint64_t frame) {
        frame_ = frame;
        peak_ = 0;
    }
    // Call when a tile is done: updates the frame's peak.
    void endTile() { peak_ = std::max(peak_, currentBytes()); }
    // The peak over the frame's tiles of the bytes of the buffers used since beginFrame.
    std::size_t frameBytes() const { return peak_; }

private:
    using Object = std::unique_ptr<void, void (*)(void*)>;
    struct Entry {
        const void* type;
        Object object;
        std::size_t (*bytes)(const void*);
        std::uint64_t frame;
    };
    std::size_t currentBytes() const {
        std::size_t bytes = 0;
        for (const Entry& e : entries_)
            if (e.frame == frame_) bytes += e.bytes(e.object.get());
        return bytes;
    }
    // A distinct address per type: writable, so that no linker folds two of them into one.
    template <class T> static inline char typeKey_ = 0;
    template <class T> static const void* typeKey() { return &typeKey_<T>; }
    template <class T> static std::size_t bytesOf(const void* object) {
        const T& t = *static_cast<const T*>(object);
        if constexpr (requires { t.heapBytes(); })
            return t.heapBytes();
        else
            return sizeof(T);
    }

    std::vector<Entry> entries_;
    std::uint64_t frame_ = 1;
    std::size_t peak_ = 0;
};

// One ScratchSlot per worker.
class WorkerScratch {
public:
    explicit WorkerScratch(std::size_t workers = 1) { resize(workers); }
    void resize(std::size_t workers) {
        while (slots_.size() < workers) {
            slots_.push_back(std::make_unique<ScratchSlot>());
            slots_.back()->beginFrame(frame_);
        }
    }
    ScratchSlot& slot(std::size_t worker) { return *slots_[worker]; }

    // Starts a frame's measurement in every slot.
    void beginFrame() {
        ++frame_;
        for (auto& s : slots_) s->beginFrame(frame_);
    }
    // This frame's bytes, over all workers and of the largest worker.
    std::size_t frameBytes() const {
        std::size_t bytes = 0;
        for (const auto& s : slots_) bytes += s->frameBytes();
        return bytes;
    }
    std::size_t largestFrameBytes() const {
        std::size_t bytes = 0;
        for (const auto& s : slots_) bytes = std::max(bytes, s->frameBytes());
        return bytes;
    }

private:
    std::vector<std::unique_ptr<ScratchSlot>> slots_;
    std::uint64_t frame_ = 1;
};

}  // namespace oitref
