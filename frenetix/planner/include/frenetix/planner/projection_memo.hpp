#pragma once

#include <bit>
#include <cstdint>
#include <unordered_map>

#include <frenetix/curvilinear/frame.hpp>

namespace frenetix::planner {

/// Frame coordinates of obstacle centres remembered by time step and exact position. Each cycle
/// projects the centres of its whole horizon, and consecutive cycles see the same centres at
/// the same steps (ground truth, or a prediction that did not change): those are looked up, not
/// projected again. Keyed by the bits of the position, so a moved centre is a new entry and the
/// result is the frame's own for every query.
class ProjectionMemo {
  public:
    explicit ProjectionMemo(const curvilinear::CurvilinearFrame& frame) : frame_(&frame) {}

    /// frame.to_frenet(c), from memory when c was asked at this step before.
    curvilinear::FrenetPoint at(int step, Vec2 c) {
        const Key k{step, std::bit_cast<std::uint64_t>(c.x), std::bit_cast<std::uint64_t>(c.y)};
        if (const auto it = memo_.find(k); it != memo_.end())
            return it->second;
        const curvilinear::FrenetPoint f = frame_->to_frenet(c);
        memo_.emplace(k, f);
        return f;
    }

    /// Forgets the steps before `step` (a cycle never asks for them again).
    void drop_before(int step) {
        std::erase_if(memo_, [step](const auto& e) { return e.first.step < step; });
    }

    [[nodiscard]] std::size_t size() const { return memo_.size(); }

  private:
    struct Key {
        int step;
        std::uint64_t x, y;
        bool operator==(const Key&) const = default;
    };
    struct Hash {
        std::size_t operator()(const Key& k) const {
            std::uint64_t h = k.x * 0x9E3779B97F4A7C15ULL;
            h ^= (k.y + 0x7F4A7C159E3779B9ULL + (h << 6) + (h >> 2));
            h ^= static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.step)) *
                 0xC2B2AE3D27D4EB4FULL;
            return static_cast<std::size_t>(h ^ (h >> 29));
        }
    };
    const curvilinear::CurvilinearFrame* frame_;
    std::unordered_map<Key, curvilinear::FrenetPoint, Hash> memo_;
};

}  // namespace frenetix::planner
