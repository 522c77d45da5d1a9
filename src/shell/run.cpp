// Headless runs and replay playback (see run.h).
#include "shell/run.h"

#include "version.h"

namespace shell {

std::vector<std::pair<std::string, std::string>> replay_settings(const settings& s, std::string_view game)
{
    std::vector<std::pair<std::string, std::string>> out;
    std::string own = std::string(game) + ".";
    for (std::size_t i = 0; i < s.size(); ++i) {
        const setting_def& d = s.def(i);
        if (d.scope == setting_scope::gameplay && (d.key.starts_with(own) || d.key.starts_with("game.")))
            out.emplace_back(d.key, s.text(d.key));
    }
    return out;
}

replay_header make_replay_header(const settings& s, std::string_view game, std::uint64_t seed)
{
    replay_header h;
    h.program_version = rh::version;
    h.game = std::string(game);
    h.seed = seed;
    if (s.find("game.tick_rate")) h.tick_rate = static_cast<std::uint32_t>(s.integer("game.tick_rate"));
    if (s.find("replay.hash_every")) h.hash_every = static_cast<std::uint32_t>(s.integer("replay.hash_every"));
    h.settings = replay_settings(s, game);
    return h;
}

run_result run_headless(game& g, const settings& s, const run_options& options)
{
    g.reset(s, options.seed);
    replay_recorder recorder(make_replay_header(s, g.id(), options.seed));
    recorder.start(g.state_hash());
    run_result result;
    for (std::int64_t t = 0; t < options.ticks; ++t) {
        input::tick_command c = options.script ? options.script->at(t) : input::tick_command{};
        g.step(c);
        recorder.record(c);
        if (recorder.hash_due()) recorder.record_hash(g.state_hash());
        result.ticks = t + 1;
        if (options.on_trace) {
            trace_record r;
            g.trace(r);
            r.tick = result.ticks;
            options.on_trace(r);
        }
        if (options.after_tick) options.after_tick(result.ticks);
        result.game_over = g.over();
        if (result.game_over && options.stop_at_game_over) break;
    }
    result.recorded = recorder.recorded();
    return result;
}

std::string play_back(game& g, const settings& s, const replay& r, std::string_view name,
                      const std::function<void(std::int64_t)>& after_tick)
{
    std::string prefix = std::string(name) + ": ";
    if (r.header.game != g.id()) return prefix + "a replay of game '" + r.header.game + "', not '" + std::string(g.id()) + "'";
    settings replayed = s;
    for (const auto& [key, value] : r.header.settings) {
        std::string error = replayed.set(key, value);
        if (!error.empty()) return prefix + "cannot apply the recorded settings: " + error;
    }
    if (replayed.find("game.tick_rate") && replayed.integer("game.tick_rate") != r.header.tick_rate)
        return prefix + "tick rate " + std::to_string(r.header.tick_rate) + " disagrees with its game.tick_rate";
    g.reset(replayed, r.header.seed);
    std::int64_t ticks = 0;
    auto mismatch = first_divergence(
        r,
        [&](const input::tick_command& c) {
            g.step(c);
            if (after_tick) after_tick(++ticks);
        },
        [&] { return g.state_hash(); });
    return mismatch ? prefix + mismatch->message() : std::string();
}

}  // namespace shell
