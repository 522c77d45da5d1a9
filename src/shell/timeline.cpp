// Moving along a replay with snapshots and re-simulation (see timeline.h).
#include "shell/timeline.h"

#include <algorithm>
#include <cassert>

namespace shell {

timeline::timeline(const replay& r, std::function<std::unique_ptr<game>()> start, timeline_config config)
    : replay_(r), start_(std::move(start)), config_(config), interval_(std::max<std::int64_t>(1, config.snapshot_every))
{
    std::int64_t end = 0;
    for (const command_run& run : replay_.runs) run_ends_.push_back(end += static_cast<std::int64_t>(run.length));
    game_ = start_();
    replay_checker checker(replay_);
    mismatch_ = checker.check(0, [&] { return game_->state_hash(); });
    keep_snapshot();
}

input::tick_command timeline::command_at(std::int64_t t) const
{
    auto run = std::upper_bound(run_ends_.begin(), run_ends_.end(), t);
    return run == run_ends_.end() ? input::tick_command{} : replay_.runs[run - run_ends_.begin()].command;
}

// Every step checks the hash points: the first pass finds a divergence,
// later passes reach the same states and so the same verdict.
void timeline::step_game()
{
    game_->step(command_at(tick_));
    ++tick_;
    ++simulated_;
    replay_checker checker(replay_);
    if (!mismatch_) mismatch_ = checker.check(static_cast<std::uint64_t>(tick_), [&] { return game_->state_hash(); });
}

bool timeline::forward()
{
    if (tick_ >= end() || (mismatch_ && static_cast<std::int64_t>(mismatch_->tick) <= tick_)) return false;
    step_game();
    keep_snapshot();
    return true;
}

bool timeline::back()
{
    if (tick_ == 0) return false;
    seek(tick_ - 1);
    return true;
}

void timeline::seek(std::int64_t t)
{
    t = std::clamp<std::int64_t>(t, 0, end());
    if (mismatch_) t = std::min(t, static_cast<std::int64_t>(mismatch_->tick));
    if (t < tick_) restore_at_or_before(t);
    while (tick_ < t && !(mismatch_ && static_cast<std::int64_t>(mismatch_->tick) <= tick_)) {
        step_game();
        keep_snapshot();
        // While re-simulating an interval to step back in it, keep finer snapshots of it.
        if (tick_ < t && fine_base_ >= 0 && tick_ > fine_base_ && tick_ < fine_base_ + interval_ &&
            (tick_ - fine_base_) % fine_every() == 0 && (fine_.empty() || fine_.back().tick < tick_) && clonable_)
            if (std::unique_ptr<game> copy = game_->clone())
                fine_.push_back({tick_, std::move(copy), 0});
    }
}

void timeline::adopt(std::int64_t t, std::unique_ptr<game> state)
{
    if (!state || t < 0 || t > end()) return seek(t);
    game_ = std::move(state);
    tick_ = t;
}

std::int64_t timeline::fine_every() const
{
    return std::max<std::int64_t>(1, interval_ / std::max<std::int64_t>(1, config_.fine_snapshots));
}

// The latest snapshot at or before t becomes the game (a copy of it, so
// the snapshot stays); without snapshots, the game starts again.
void timeline::restore_at_or_before(std::int64_t t)
{
    auto later = [](std::int64_t tick, const snapshot& s) { return tick < s.tick; };
    auto c = std::upper_bound(coarse_.begin(), coarse_.end(), t, later);
    if (c == coarse_.begin()) {
        game_ = start_();
        tick_ = 0;
        fine_.clear();
        fine_base_ = -1;
        return;
    }
    const snapshot& base = *std::prev(c);
    if (fine_base_ != base.tick) {
        fine_.clear();
        fine_base_ = base.tick;
    }
    auto f = std::upper_bound(fine_.begin(), fine_.end(), t, later);
    const snapshot& from = f == fine_.begin() ? base : *std::prev(f);
    fine_.erase(f, fine_.end());  // stepping back never needs the later ones again
    std::unique_ptr<game> copy = from.state->clone();
    assert(copy);
    game_ = std::move(copy);
    tick_ = from.tick;
}

void timeline::keep_snapshot()
{
    if (!clonable_ || config_.memory_cap == 0 || tick_ % interval_ != 0) return;
    if (!coarse_.empty() && coarse_.back().tick >= tick_) return;
    std::unique_ptr<game> copy = game_->clone();
    if (!copy) {
        clonable_ = false;
        return;
    }
    std::size_t bytes = std::max<std::size_t>(1, copy->footprint());
    coarse_.push_back({tick_, std::move(copy), bytes});
    coarse_bytes_ += bytes;
    while (coarse_bytes_ > config_.memory_cap && coarse_.size() > 1) thin_out();
}

// Keeps the snapshots at multiples of twice the interval (tick 0 among them).
void timeline::thin_out()
{
    interval_ *= 2;
    std::vector<snapshot> kept;
    coarse_bytes_ = 0;
    for (snapshot& s : coarse_)
        if (s.tick % interval_ == 0) {
            coarse_bytes_ += s.bytes;
            kept.push_back(std::move(s));
        }
    coarse_ = std::move(kept);
    fine_.clear();
    fine_base_ = -1;
}

}  // namespace shell
