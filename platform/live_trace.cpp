#include "live_trace.h"

#include "input/action_map.h"
#include "shell/trace.h"

namespace platform {

namespace {

const char* view_name(app::view v)
{
    switch (v) {
    case app::view::menu: return "menu";
    case app::view::playing: return "playing";
    case app::view::demo: return "demo";
    case app::view::service: return "service";
    case app::view::tour: return "tour";
    }
    return "menu";
}

}  // namespace

std::string live_trace_line(std::int64_t tick, const input::tick_command& command, bool hold,
                            const app::application& a)
{
    std::string line = "{\"tick\":" + std::to_string(tick) + ",\"view\":\"" + view_name(a.current_view()) +
                       "\",\"hold\":" + (hold ? "true" : "false") + ",\"actions\":[";
    bool first = true;
    for (int i = 0; i < static_cast<int>(input::action::count); ++i) {
        auto act = static_cast<input::action>(i);
        if (!command.held(act)) continue;
        line += (first ? "" : ",") + shell::json_string(input::action_name(act));
        first = false;
    }
    line += "],\"stick\":[" + std::to_string(command.stick_x) + "," + std::to_string(command.stick_y) + "]";
    if (const shell::game* g = a.running()) {
        shell::trace_record r;
        g->trace(r);
        r.tick = tick;
        std::string record = shell::trace_line(r);
        while (!record.empty() && record.back() == '\n') record.pop_back();
        line += ",\"game\":" + record;
    }
    return line + "}\n";
}

}  // namespace platform
