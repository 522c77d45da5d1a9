// High-score tables, one per game, with the settings variant of each run
// (settings::variant) so that scores of changed games are kept apart and
// marked. Tables are text files with a checksum, replaced atomically; a
// damaged table is moved aside with a message and a fresh one started.
//
// File format (DATA_DIR/GAME.scores, UTF-8 text, fields separated by tabs):
//   relhell-scores 1
//   game GAME
//   entry NAME TICKS SCORES VARIANT REASON      (one line per entry)
//   checksum HEX
// where SCORES is a comma-separated list of numbers (shortest round-trip
// decimal), VARIANT may be empty (default settings), and HEX is the 16-digit
// FNV-1a-64 hash (state_hash) of every byte before the checksum line.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "host/files.h"

namespace shell {

struct score_entry {
    std::string name;            // as entered with the name picker
    std::int64_t ticks = 0;      // length of the game in simulation ticks
    std::vector<double> scores;  // AdS: platinum, plasteel, uranium; dS: the main star's time
    std::string variant;         // settings::variant() of the run, "" for defaults
    std::string reason;          // why the game ended
    double total() const;
    bool operator==(const score_entry&) const = default;
};

// The sort key of an entry: the score at `index`, or the sum when `index`
// is past the last score (the "total" choice of scores.sort_by).
double score_key(const score_entry& e, std::size_t index);

class score_table {
public:
    explicit score_table(std::string game = {}, std::size_t per_variant = 10)
        : game_(std::move(game)), per_variant_(per_variant)
    {
    }

    // Inserts in order of total (equal totals: the earlier entry first) and
    // keeps at most per_variant entries of each variant. Text fields are
    // cleaned of tabs and control characters and non-finite scores read 0. Returns the entry's rank
    // among those of its variant, or -1 when it did not make the table.
    int insert(score_entry e);
    // Whether insert() would keep an entry with these scores.
    bool qualifies(const score_entry& e) const;

    // The entries of one variant, best first by score_key(index).
    std::vector<score_entry> ranking(std::string_view variant, std::size_t index) const;

    const std::string& game() const { return game_; }
    const std::vector<score_entry>& entries() const { return entries_; }
    bool operator==(const score_table&) const = default;

private:
    std::string game_;
    std::size_t per_variant_;
    std::vector<score_entry> entries_;
};

std::string format_scores(const score_table& t);

// Parses a table file; "" and the table, or "NAME:LINE: reason".
std::string parse_scores(std::string_view text, std::string_view name, score_table& out);

struct loaded_scores {
    score_table table;
    std::string message;  // non-empty when the file was unreadable or damaged
};

std::string scores_path(const std::string& data_dir, std::string_view game);

// Loads DATA_DIR/GAME.scores. A missing file gives an empty table; a
// damaged one is renamed to GAME.scores.bad-N (first free N) and an empty
// table returned, with a message saying so.
loaded_scores load_scores(host::file_store& files, const std::string& data_dir, std::string_view game);

// Writes the table atomically, creating the directory. "" or the error.
std::string save_scores(host::file_store& files, const std::string& data_dir, const score_table& t);

}  // namespace shell
