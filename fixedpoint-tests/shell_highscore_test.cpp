// High-score tables: ordering and per-variant limits, the file format and
// its checksum, a damaged file moved aside, and the letter picker.
#include <gtest/gtest.h>

#include <string>

#include "host/files.h"
#include "shell/highscore.h"
#include "shell/name_picker.h"

namespace {

shell::score_entry entry(std::string name, double platinum, std::string variant = "")
{
    return {std::move(name), 7200, {platinum, 1, 0.5}, std::move(variant), "hull destroyed"};
}

TEST(ShellScores, TableKeepsTheBestOfEachVariantInOrder)
{
    shell::score_table t("ads", 3);
    EXPECT_EQ(t.insert(entry("A", 10)), 0);
    EXPECT_EQ(t.insert(entry("B", 30)), 0);
    EXPECT_EQ(t.insert(entry("C", 20)), 1);
    EXPECT_EQ(t.insert(entry("D", 20)), 2);  // ties go after the earlier entry
    EXPECT_EQ(t.insert(entry("E", 5)), -1);  // full, and worse than all
    EXPECT_EQ(t.insert(entry("X", 1, "ads.accel=4")), 0);  // another variant has its own list
    auto best = t.ranking("", 3);
    ASSERT_EQ(best.size(), 3u);
    EXPECT_EQ(best[0].name, "B");
    EXPECT_EQ(best[1].name, "C");
    EXPECT_EQ(best[2].name, "D");
    EXPECT_EQ(t.ranking("ads.accel=4", 3).size(), 1u);
    EXPECT_FALSE(t.qualifies(entry("F", 0)));
    EXPECT_TRUE(t.qualifies(entry("F", 100)));
}

TEST(ShellScores, RankingBySingleScore)
{
    shell::score_table t("ads");
    t.insert({"P", 1, {5, 0, 0}, "", ""});
    t.insert({"Q", 1, {1, 9, 0}, "", ""});
    EXPECT_EQ(t.ranking("", 0)[0].name, "P");  // by platinum
    EXPECT_EQ(t.ranking("", 1)[0].name, "Q");  // by plasteel
    EXPECT_EQ(t.ranking("", 3)[0].name, "Q");  // by total
}

TEST(ShellScores, FileRoundTripsAndTextIsCleaned)
{
    shell::score_table t("ds");
    t.insert({"ANN", 123456, {0.1 + 0.2}, "ds.accel=2;game.tick_rate=240", "drifted\taway\n"});
    t.insert({"BOB", 5, {1e300}, "", "oxygen ran out"});
    t.insert({"NAN", 5, {0.0 / 0.0}, "", ""});
    std::string text = shell::format_scores(t);
    EXPECT_EQ(text.find("drifted\t"), std::string::npos);
    shell::score_table back;
    ASSERT_EQ(shell::parse_scores(text, "ds.scores", back), "");
    EXPECT_EQ(back, t);
    EXPECT_EQ(back.entries()[1].scores[0], 0.1 + 0.2);  // exact round trip
    EXPECT_EQ(back.entries()[0].reason, "oxygen ran out");
    EXPECT_EQ(back.entries()[2].scores[0], 0.0);        // NaN stored as 0
}

TEST(ShellScores, AnyDamageIsDetected)
{
    shell::score_table t("ads");
    t.insert(entry("ANN", 12));
    t.insert(entry("BOB", 3, "ads.rock_density=1"));
    std::string text = shell::format_scores(t);
    shell::score_table out;
    for (std::size_t n = 0; n < text.size(); ++n)
        EXPECT_NE(shell::parse_scores(text.substr(0, n), "s", out), "") << "cut at " << n;
    for (std::size_t i = 0; i < text.size(); ++i) {
        std::string bad = text;
        bad[i] = static_cast<char>(bad[i] ^ 0x04);
        std::string error = shell::parse_scores(bad, "s", out);
        EXPECT_EQ(error.rfind("s:", 0), 0u) << "byte " << i << ": " << error;
    }
    EXPECT_EQ(shell::parse_scores("hello\n", "f", out), "f:1: not a high-score table (expected 'relhell-scores 1')");
}

TEST(ShellScores, DamagedFileIsMovedAsideAndAFreshTableStarted)
{
    host::memory_files files;
    shell::score_table t("ads");
    t.insert(entry("ANN", 12));
    ASSERT_EQ(shell::save_scores(files, "/d", t), "");
    shell::loaded_scores good = shell::load_scores(files, "/d", "ads");
    EXPECT_EQ(good.message, "");
    EXPECT_EQ(good.table, t);

    files.files["/d/ads.scores"][40] ^= 1;
    shell::loaded_scores bad = shell::load_scores(files, "/d", "ads");
    EXPECT_TRUE(bad.table.entries().empty());
    EXPECT_EQ(bad.message, "/d/ads.scores:4: checksum mismatch (the table is damaged); moved aside to "
                           "/d/ads.scores.bad-1, starting a fresh table");
    EXPECT_FALSE(files.exists("/d/ads.scores"));
    EXPECT_TRUE(files.exists("/d/ads.scores.bad-1"));

    files.files["/d/ads.scores"] = "junk";
    EXPECT_NE(shell::load_scores(files, "/d", "ads").message.find("bad-2"), std::string::npos);
    EXPECT_EQ(shell::load_scores(files, "/d", "ads").message, "");  // now missing: a fresh table, quietly
}

TEST(ShellScores, NoDataDirectoryIsReportedNotGuessed)
{
    host::memory_files files;
    EXPECT_NE(shell::load_scores(files, "", "ads").message.find("no data directory"), std::string::npos);
    EXPECT_NE(shell::save_scores(files, "", shell::score_table("ads")).find("no data directory"), std::string::npos);
    EXPECT_TRUE(files.files.empty());
}

TEST(ShellScores, TableOfAnotherGameIsRejected)
{
    host::memory_files files;
    files.files["/d/ads.scores"] = shell::format_scores(shell::score_table("ds"));
    EXPECT_EQ(shell::load_scores(files, "/d", "ads").message.rfind("/d/ads.scores:2: table of game 'ds'", 0), 0u);
}

void press(shell::name_picker& p, shell::menu_key k, int times = 1)
{
    for (int i = 0; i < times; ++i) p.press(k);
}

TEST(ShellNamePicker, EntersANameWithUpDownAndOk)
{
    using k = shell::menu_key;
    shell::name_picker p(8);
    EXPECT_EQ(p.glyph(), 'A');
    press(p, k::up, 1);  // B
    press(p, k::ok);
    EXPECT_EQ(p.glyph(), 'B');  // the next slot starts on the same letter
    press(p, k::down, 2);       // B, A, then below A wraps round to the END symbol
    EXPECT_EQ(p.glyph(), shell::name_picker::end_symbol);
    press(p, k::up);  // back to A
    press(p, k::ok);
    EXPECT_EQ(p.name(), "BA");
    EXPECT_EQ(p.cursor(), 2u);
    press(p, k::down);  // END
    press(p, k::ok);
    EXPECT_TRUE(p.done());
    EXPECT_EQ(p.name(), "BA");
    press(p, k::up);  // ignored once done
    EXPECT_EQ(p.name(), "BA");
}

TEST(ShellNamePicker, DeleteBackAndFullRow)
{
    using k = shell::menu_key;
    shell::name_picker p(3);
    press(p, k::ok, 2);  // "AA"
    press(p, k::down, 2);  // END, then DELETE
    EXPECT_EQ(p.glyph(), shell::name_picker::delete_symbol);
    press(p, k::ok);
    EXPECT_EQ(p.name(), "A");
    press(p, k::back);  // step back: the last letter is under the cursor again
    EXPECT_EQ(p.cursor(), 0u);
    EXPECT_EQ(p.glyph(), 'A');
    press(p, k::down);  // END on an empty name does nothing
    press(p, k::ok);
    EXPECT_FALSE(p.done());
    press(p, k::up, 2);  // A, B
    press(p, k::ok, 3);  // the row of 3 fills and finishes
    EXPECT_TRUE(p.done());
    EXPECT_EQ(p.name(), "BBB");
}

TEST(ShellNamePicker, BlankRowWaitsForADelete)
{
    using k = shell::menu_key;
    shell::name_picker p(2);
    press(p, k::up, 36);  // ' ' is the 37th glyph
    EXPECT_EQ(p.glyph(), ' ');
    press(p, k::ok, 5);
    EXPECT_FALSE(p.done());
    EXPECT_EQ(p.cursor(), 2u);
    press(p, k::back);
    press(p, k::down, 36);  // back to 'A'
    press(p, k::ok);
    EXPECT_TRUE(p.done());
    EXPECT_EQ(p.name(), " A");
}

}  // namespace
