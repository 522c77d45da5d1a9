// High-score tables and their files (format in highscore.h).
#include "shell/highscore.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "shell/state_hash.h"

namespace shell {
namespace {

constexpr std::string_view header = "relhell-scores 1";
constexpr std::size_t max_field = 200;
constexpr std::size_t max_scores = 8;
constexpr std::size_t max_entries = 10000;
constexpr const char* no_data_dir =
    "no data directory (set XDG_DATA_HOME or HOME, or use --data-dir); high scores will not be kept";

std::string clean(std::string s)
{
    for (char& c : s)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
    if (s.size() > max_field) s.resize(max_field);
    return s;
}

std::string number_text(double v)
{
    char text[32];
    auto [end, ec] = std::to_chars(text, text + sizeof text, v);
    return ec == std::errc() ? std::string(text, end) : std::string("0");
}

std::string hex64(std::uint64_t v)
{
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
    return text;
}

std::uint64_t checksum_of(std::string_view text)
{
    state_hash h;
    h.add_bytes(text.data(), text.size());
    return h.value();
}

std::vector<std::string_view> split(std::string_view s, char sep)
{
    std::vector<std::string_view> parts;
    for (;;) {
        auto at = s.find(sep);
        parts.push_back(s.substr(0, at));
        if (at == std::string_view::npos) return parts;
        s.remove_prefix(at + 1);
    }
}

template <class T>
bool parse_number(std::string_view s, T& v)
{
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return ec == std::errc() && end == s.data() + s.size() && !s.empty();
}

// One "entry" line: returns "" or the reason.
std::string parse_entry(std::string_view line, score_entry& e)
{
    auto fields = split(line, '\t');
    if (fields.size() != 6 || fields[0] != "entry") return "expected 'entry' and 5 tab-separated fields";
    e.name = std::string(fields[1]);
    if (!parse_number(fields[2], e.ticks) || e.ticks < 0) return "bad tick count '" + std::string(fields[2]) + "'";
    auto scores = split(fields[3], ',');
    if (scores.size() > max_scores) return "too many scores";
    for (auto s : scores) {
        double v = 0;
        if (!parse_number(s, v) || !std::isfinite(v)) return "bad score '" + std::string(s) + "'";
        e.scores.push_back(v);
    }
    e.variant = std::string(fields[4]);
    e.reason = std::string(fields[5]);
    for (const auto* f : {&e.name, &e.variant, &e.reason})
        if (f->size() > max_field || clean(*f) != *f) return "bad text field";
    return {};
}

std::string free_bad_name(host::file_store& files, const std::string& path)
{
    for (int n = 1; n < 1000; ++n) {
        std::string candidate = path + ".bad-" + std::to_string(n);
        if (!files.exists(candidate)) return candidate;
    }
    return path + ".bad";
}

}  // namespace

double score_entry::total() const
{
    double sum = 0;
    for (double s : scores) sum += s;
    return sum;
}

double score_key(const score_entry& e, std::size_t index)
{
    return index < e.scores.size() ? e.scores[index] : e.total();
}

bool score_table::qualifies(const score_entry& e) const
{
    std::size_t same = 0;
    for (const auto& x : entries_)
        if (x.variant == e.variant && x.total() >= e.total()) ++same;
    return same < per_variant_;
}

int score_table::insert(score_entry e)
{
    if (!qualifies(e)) return -1;
    e.name = clean(std::move(e.name));
    e.variant = clean(std::move(e.variant));
    e.reason = clean(std::move(e.reason));
    for (double& s : e.scores)
        if (!std::isfinite(s)) s = 0;
    if (e.scores.size() > max_scores) e.scores.resize(max_scores);
    auto at = std::find_if(entries_.begin(), entries_.end(), [&](const score_entry& x) { return x.total() < e.total(); });
    at = entries_.insert(at, std::move(e));
    const score_entry& placed = *at;
    int rank = 0;
    for (auto it = entries_.begin(); it != at; ++it) rank += it->variant == placed.variant;
    // Drop the worst of this variant when it now has one too many.
    std::size_t count = 0;
    for (auto it = entries_.begin(); it != entries_.end(); ++it)
        if (it->variant == placed.variant && ++count > per_variant_) {
            entries_.erase(it);
            break;
        }
    return rank;
}

std::vector<score_entry> score_table::ranking(std::string_view variant, std::size_t index) const
{
    std::vector<score_entry> out;
    for (const auto& e : entries_)
        if (e.variant == variant) out.push_back(e);
    std::stable_sort(out.begin(), out.end(),
                     [&](const score_entry& a, const score_entry& b) { return score_key(a, index) > score_key(b, index); });
    return out;
}

std::string format_scores(const score_table& t)
{
    std::string out = std::string(header) + "\ngame " + t.game() + "\n";
    for (const auto& e : t.entries()) {
        std::string scores;
        for (double s : e.scores) scores += (scores.empty() ? "" : ",") + number_text(s);
        out += "entry\t" + e.name + "\t" + std::to_string(e.ticks) + "\t" + scores + "\t" + e.variant + "\t" +
               e.reason + "\n";
    }
    return out + "checksum " + hex64(checksum_of(out)) + "\n";
}

std::string parse_scores(std::string_view text, std::string_view name, score_table& out)
{
    auto where = [&](std::size_t line) { return std::string(name) + ":" + std::to_string(line) + ": "; };
    if (text.empty() || text.back() != '\n') return where(1) + "the file is cut short";
    auto lines = split(text.substr(0, text.size() - 1), '\n');
    if (lines.size() < 3 || lines[0] != header) return where(1) + "not a high-score table (expected '" + std::string(header) + "')";
    if (lines[1].substr(0, 5) != "game " || lines[1].size() == 5) return where(2) + "expected 'game NAME'";
    std::string_view last = lines.back();
    std::size_t body_size = text.size() - last.size() - 1;
    if (last != "checksum " + hex64(checksum_of(text.substr(0, body_size))))
        return where(lines.size()) + "checksum mismatch (the table is damaged)";
    if (lines.size() - 3 > max_entries) return where(3) + "too many entries";
    score_table t(std::string(lines[1].substr(5)), max_entries);
    for (std::size_t i = 2; i + 1 < lines.size(); ++i) {
        score_entry e;
        std::string error = parse_entry(lines[i], e);
        if (!error.empty()) return where(i + 1) + error;
        t.insert(std::move(e));
    }
    out = score_table(t.game());
    for (const auto& e : t.entries()) out.insert(e);
    return {};
}

std::string scores_path(const std::string& data_dir, std::string_view game)
{
    return data_dir + "/" + std::string(game) + ".scores";
}

loaded_scores load_scores(host::file_store& files, const std::string& data_dir, std::string_view game)
{
    loaded_scores result{score_table(std::string(game)), {}};
    if (data_dir.empty()) {
        result.message = no_data_dir;
        return result;
    }
    std::string path = scores_path(data_dir, game);
    host::read_result r = files.read(path);
    if (r.status == host::read_status::missing) return result;
    if (r.status == host::read_status::failed) {
        result.message = r.error + "; high scores will not be kept";
        return result;
    }
    score_table parsed;
    std::string error = parse_scores(r.data, path, parsed);
    if (error.empty() && parsed.game() != game) error = path + ":2: table of game '" + parsed.game() + "'";
    if (error.empty()) {
        result.table = std::move(parsed);
        return result;
    }
    std::string aside = free_bad_name(files, path);
    std::string moved = files.rename(path, aside);
    result.message = error + (moved.empty() ? "; moved aside to " + aside + ", starting a fresh table"
                                            : "; could not move it aside (" + moved + ")");
    return result;
}

std::string save_scores(host::file_store& files, const std::string& data_dir, const score_table& t)
{
    if (data_dir.empty()) return no_data_dir;
    std::string error = files.make_dirs(data_dir);
    return error.empty() ? files.write_atomic(scores_path(data_dir, t.game()), format_scores(t)) : error;
}

}  // namespace shell
