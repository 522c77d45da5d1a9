// Settings start-up and the headless command (see startup.h).
#include "shell/startup.h"

#include "shell/input_script.h"
#include "shell/replay.h"
#include "shell/run.h"
#include "shell/trace.h"

namespace shell {
namespace {

void say(const headless_io& io, std::string_view message)
{
    if (io.log) io.log(message);
}

int check_replay(const shell_options& o, const settings& s, host::file_store& files, const game_factory& make_game,
                 const headless_io& io)
{
    host::read_result file = files.read(o.replay_file);
    if (file.status != host::read_status::ok) return say(io, file.error), exit_bad_input;
    decoded_replay d = decode_replay(file.data, o.replay_file);
    if (!d.value) return say(io, d.error), exit_bad_input;
    std::unique_ptr<game> g = make_game(d.value->header.game);
    if (!g) return say(io, o.replay_file + ": unknown game '" + d.value->header.game + "'"), exit_bad_input;
    std::string error = play_back(*g, s, *d.value, o.replay_file, io.after_tick);
    if (!error.empty()) return say(io, error), exit_diverged;
    say(io, o.replay_file + ": " + std::to_string(d.value->ticks) + " ticks replayed, every hash matches");
    return exit_ok;
}

}  // namespace

std::vector<std::string> configure(host::file_store& files, const environment& env, const shell_options& o,
                                   settings& s)
{
    std::string user = o.config_file.empty() ? user_config_file(env) : o.config_file;
    std::vector<std::string> diagnostics = load_config(files, {system_config_file, user}, s);
    for (const auto& assignment : o.sets) {
        std::string error = apply_override(s, assignment);
        if (!error.empty()) diagnostics.push_back(error);
    }
    return diagnostics;
}

int run_headless_command(const shell_options& o, const settings& s, host::file_store& files,
                         const game_factory& make_game, const headless_io& io)
{
    if (!o.replay_file.empty()) return check_replay(o, s, files, make_game, io);
    std::unique_ptr<game> g = make_game(o.game);
    if (!g) return say(io, "--game: unknown game '" + o.game + "'"), exit_bad_input;
    input_script script;
    if (!o.input_file.empty()) {
        host::read_result file = files.read(o.input_file);
        if (file.status != host::read_status::ok) return say(io, file.error), exit_bad_input;
        std::vector<std::string> errors = parse_input_script(file.data, o.input_file, script);
        for (const auto& e : errors) say(io, e);
        if (!errors.empty()) return exit_bad_input;
    }
    run_options run;
    run.seed = o.seed;
    run.ticks = o.ticks;
    run.script = o.input_file.empty() ? nullptr : &script;
    if (io.trace) run.on_trace = [&](const trace_record& r) { io.trace(trace_line(r)); };
    run.after_tick = io.after_tick;
    run_result result = run_headless(*g, s, run);
    if (!o.record_file.empty()) {
        std::string error = files.write_atomic(o.record_file, encode_replay(result.recorded));
        if (!error.empty()) return say(io, error), exit_bad_input;
    }
    return exit_ok;
}

}  // namespace shell
