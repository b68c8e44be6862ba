// Reading tables: CSV quoting, missing columns, non-numeric cells, SQLite.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>

#include "common/error.h"
#include "stats/csv.h"
#include "stats/groups.h"
#include "stats/table.h"

namespace reckon::stats {
namespace {

TEST(Csv, QuotedFieldsKeepCommasQuotesAndNewlines) {
  const Table t = parse_csv("a,b\n1,\"x, \"\"y\"\"\nz\"\r\n2,\n", "inline");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.text(0, 1), "x, \"y\"\nz");
  EXPECT_FALSE(t.number(1, 1).has_value());  // empty cell: no value
  EXPECT_EQ(*t.number(1, 0), 2.0);
}

TEST(Csv, RaggedRowIsAnError) { EXPECT_THROW(parse_csv("a,b\n1\n", "inline"), InputError); }

TEST(Table, MissingColumnNamesTheColumnAndTheFile) {
  const Table t = parse_csv("rp,chr\n1,5\n", "ratings.csv");
  try {
    t.column("pior");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "column");
    EXPECT_NE(std::string(e.what()).find("'pior'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("ratings.csv"), std::string::npos);
  }
}

TEST(Table, NonNumericCellNamesRowAndColumn) {
  const Table t = parse_csv("rp,chr\n1,5\n2,five\n", "ratings.csv");
  try {
    split_samples(t, "chr", {}, Grouping::none);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("row 3 column chr"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("'five'"), std::string::npos);
  }
}

TEST(Groups, ResearchPilotGroupsAndMissingCells) {
  const Table t = parse_csv("rp,tau,chr\n1,33,6\n4,33,5\n2,33,\n5,67,7\n", "inline");
  const auto s = split_samples(t, "chr", {"tau"}, Grouping::rp);
  ASSERT_EQ(s.size(), 5u);  // RP 33, RP 67, FTE 33, FTE 67, Pilot 33
  EXPECT_EQ(s[0].group, "RP");
  EXPECT_EQ(s[0].values, (std::vector<double>{6, 5}));
  EXPECT_EQ(s[0].missing, 1u);
  EXPECT_EQ(s[2].group, "FTE");
  EXPECT_EQ(s[4].group, "Pilot");
  EXPECT_EQ(s[4].values, (std::vector<double>{6}));
  EXPECT_THROW(rp_group(7), InputError);
  EXPECT_THROW(split_samples(parse_csv("x,chr\n1,2\n", "f"), "chr", {}, Grouping::rp), InputError);
}

// role: the group a session recorded, whatever the pilot's number (RP 7 is
// an FTE here; RP 2 a pilot).
TEST(Groups, RecordedRoles) {
  const Table t = parse_csv("rp,group,tau,chr\n7,FTE,33,6\n2,Pilot,33,4\n8,FTE,33,5\n", "inline");
  const auto s = split_samples(t, "chr", {"tau"}, Grouping::role);
  ASSERT_EQ(s.size(), 3u);  // RP, FTE, Pilot at 33
  EXPECT_EQ(s[0].group, "RP");
  EXPECT_EQ(s[0].values, (std::vector<double>{6, 4, 5}));
  EXPECT_EQ(s[1].group, "FTE");
  EXPECT_EQ(s[1].values, (std::vector<double>{6, 5}));
  EXPECT_EQ(s[2].group, "Pilot");
  EXPECT_EQ(s[2].values, (std::vector<double>{4}));
  EXPECT_EQ(parse_grouping("role"), Grouping::role);
  // rp would refuse RP 7; role refuses a group that is neither.
  EXPECT_THROW(split_samples(t, "chr", {}, Grouping::rp), InputError);
  try {
    split_samples(parse_csv("group,chr\nPilot,2\nTP,3\n", "f"), "chr", {}, Grouping::role);
    ADD_FAILURE() << "a group 'TP' was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "f row 3 column group");
    EXPECT_EQ(e.value(), "'TP'");
  }
  EXPECT_THROW(split_samples(parse_csv("rp,chr\n1,2\n", "f"), "chr", {}, Grouping::role), InputError);
}

TEST(Sqlite, ReadsASessionTable) {
  const auto path = std::filesystem::temp_directory_path() / "reckon_stats_test.db";
  std::filesystem::remove(path);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db,
                         "CREATE TABLE ratings(rp INTEGER, tau_d_ms REAL, chr REAL);"
                         "INSERT INTO ratings VALUES (1, 33, 6), (4, 33, 5), (2, 33, NULL);",
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  const Table t = read_table(path.string());
  EXPECT_EQ(t.columns, (std::vector<std::string>{"rp", "tau_d_ms", "chr"}));
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(*t.number(1, 2), 5.0);
  EXPECT_FALSE(t.number(2, 2).has_value());  // NULL -> no value
  EXPECT_THROW(read_table(path.string(), "passes"), InputError);
  EXPECT_THROW(read_table(path.string(), "x; DROP TABLE ratings"), InputError);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace reckon::stats
