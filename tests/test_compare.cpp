// `leap compare` and `leap sweep` without the solver: the reference CSV and summary.json readers,
// the comparison of a hand-written run (tests/data/compare_run) with a hand-written reference file,
// the splitting and combining of --vary values, sweep.csv, and a sweep over a stand-in runner.
// Every expected number below was worked out by hand from those files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "drivers/compare.hpp"
#include "drivers/sweep.hpp"
#include "drivers/toml_reader.hpp"

using namespace leap::drivers;
namespace fs = std::filesystem;

namespace {

const fs::path kRun = fs::path(LEAP_TEST_DATA) / "compare_run";

std::string read_all(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The message of the CaseError that f throws, or "" when it throws none.
template <class F>
std::string case_error(F f) {
  try {
    f();
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ReferenceCsv, QuotedFieldsKeepTheirCommas) {
  const auto f = split_csv_line(R"(a,"b, c",,"say ""x""",d)");
  ASSERT_EQ(f.size(), 5u);
  EXPECT_EQ(f[0], "a");
  EXPECT_EQ(f[1], "b, c");
  EXPECT_EQ(f[2], "");
  EXPECT_EQ(f[3], "say \"x\"");
  EXPECT_EQ(f[4], "d");
  EXPECT_EQ(split_csv_line("x,y\r").back(), "y");
  EXPECT_THROW(split_csv_line(R"(a,"open)"), std::invalid_argument);
  EXPECT_THROW(split_csv_line(R"(a,"b"c)"), std::invalid_argument);
}

TEST(ReferenceCsv, ReadsRowsAndSkipsComments) {
  const auto rows = read_reference_csv(kRun / "reference.csv");
  ASSERT_EQ(rows.size(), 10u);
  EXPECT_EQ(rows[0].case_name, "sphere_entry");
  EXPECT_EQ(rows[0].quantity, "pinch_off_time_paper");
  EXPECT_DOUBLE_EQ(rows[0].value, 65.0);
  EXPECT_EQ(rows[0].unit, "ms");
  EXPECT_EQ(
      rows[0].where,
      "sec. 2.7, Fig. 5: pinch-off at t = 65 ms after the sphere centre crosses the free surface");
  EXPECT_EQ(rows[0].line, 4);
  EXPECT_EQ(rows[3].quantity, "vertical_velocity_initial");
  EXPECT_EQ(rows[3].line, 8);  // after a blank line
  EXPECT_EQ(rows[6].quantity, "time_com_at_surface");
  EXPECT_EQ(rows[6].line, 12);  // after an indented comment
  EXPECT_DOUBLE_EQ(rows[5].value, -10.0);
}

TEST(ReferenceCsv, MalformedLineIsAnErrorNamingTheLine) {
  const std::string header = "# comment\ncase,quantity,value,unit,where\n";
  const auto error_of = [&](const std::string& body) {
    std::istringstream in(header + body);
    return case_error([&] { read_reference_csv(in, "ref.csv"); });
  };
  EXPECT_NE(error_of("a,b,1,m,w\na,b,1,m\n").find("ref.csv:4:"), std::string::npos);
  EXPECT_NE(error_of("a,b,one,m,w\n").find("ref.csv:3:"), std::string::npos);
  EXPECT_NE(error_of("a,b,1,m,\"open\n").find("ref.csv:3:"), std::string::npos);
  std::istringstream no_header("a,b,1,m,w\n");
  EXPECT_NE(case_error([&] { read_reference_csv(no_header, "ref.csv"); }).find("ref.csv:1:"),
            std::string::npos);
  EXPECT_NE(
      case_error([] { read_reference_csv(fs::path(kRun / "absent.csv")); }).find("absent.csv"),
      std::string::npos);
}

TEST(SummaryJson, ParsesNestedObjectsNumbersStringsAndNull) {
  const JsonValue v = parse_json(R"({"a": {"b": {"c": -1.25e-3}}, "s": "x\"y\\n\u00b5", "n": null,
                                     "t": true, "f": false, "l": [1, [2, 3], {}], "e": {}})",
                                 "inline.json");
  ASSERT_EQ(v.type, JsonValue::Type::object);
  const JsonValue* c = v.at_path("a.b.c");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->type, JsonValue::Type::number);
  EXPECT_DOUBLE_EQ(c->number, -0.00125);
  EXPECT_EQ(v.find("s")->string, "x\"y\\n\xC2\xB5");
  EXPECT_EQ(v.find("n")->type, JsonValue::Type::null);
  EXPECT_TRUE(v.find("t")->boolean);
  EXPECT_EQ(v.find("f")->type, JsonValue::Type::boolean);
  EXPECT_FALSE(v.find("f")->boolean);
  ASSERT_EQ(v.find("l")->array.size(), 3u);
  EXPECT_DOUBLE_EQ(v.find("l")->array[1].array[1].number, 3.0);
  EXPECT_EQ(v.at_path("a.x"), nullptr);
  EXPECT_EQ(v.at_path("s.x"), nullptr);  // a string has no members
  EXPECT_TRUE(v.find("e")->object.empty());
}

TEST(SummaryJson, MalformedTextNamesFileLineAndColumn) {
  EXPECT_NE(case_error([] { parse_json("{\n  \"a\": tru\n}", "x.json"); }).find("x.json:2:8:"),
            std::string::npos);
  EXPECT_NE(case_error([] { parse_json("{\"a\": 1,}", "x.json"); }).find("x.json:1:9:"),
            std::string::npos);
  EXPECT_NE(case_error([] { parse_json("[1 2]", "x.json"); }).find("x.json"), std::string::npos);
  EXPECT_NE(case_error([] { parse_json("\"open", "x.json"); }).find("unterminated"),
            std::string::npos);
  EXPECT_NE(case_error([] { read_json_file(kRun / "absent.json"); }).find("absent.json"),
            std::string::npos);
}

TEST(Compare, FakeJumpRunAgainstReferenceRows) {
  const JsonValue summary = read_json_file(kRun / "summary.json");
  EXPECT_EQ(reference_case(summary), "dolphin_jump_theta60_v4");
  const auto rows = compare_rows(summary, read_reference_csv(kRun / "reference.csv"));
  // sphere_entry and dolphin_jump_theta70_v4 rows are not this run's.
  ASSERT_EQ(rows.size(), 8u);

  EXPECT_EQ(rows[0].quantity, "body_length");  // body.length_m absent
  EXPECT_FALSE(rows[0].leap);
  EXPECT_EQ(rows[0].note, "not reached");

  EXPECT_EQ(rows[1].quantity, "body_mass");  // 320 kg against 316 kg
  EXPECT_DOUBLE_EQ(*rows[1].leap, 320.0);
  EXPECT_NEAR(*rows[1].difference(), 4.0, 1e-12);
  EXPECT_NEAR(*rows[1].relative_percent(), 1.2658227848, 1e-9);  // 400 / 316
  EXPECT_EQ(rows[1].unit, "kg");

  EXPECT_EQ(rows[2].quantity, "vertical_velocity_initial");  // 3.9 against 4.0 m/s
  EXPECT_NEAR(*rows[2].difference(), -0.1, 1e-12);
  EXPECT_NEAR(*rows[2].relative_percent(), -2.5, 1e-9);

  EXPECT_EQ(rows[3].quantity, "vertical_velocity_at_tI_plus");  // 6.56 against 6.4 m/s
  EXPECT_NEAR(*rows[3].difference(), 0.16, 1e-12);
  EXPECT_NEAR(*rows[3].relative_percent(), 2.5, 1e-9);

  EXPECT_EQ(rows[4].quantity, "pitch_after_reentry");  // null in the summary
  EXPECT_FALSE(rows[4].leap);
  EXPECT_EQ(rows[4].note, "not reached");
  EXPECT_DOUBLE_EQ(rows[4].reference, -10.0);

  EXPECT_EQ(rows[5].quantity, "time_com_at_surface");  // 0.969 s against 950 ms
  EXPECT_NEAR(rows[5].reference, 0.95, 1e-12);
  EXPECT_EQ(rows[5].unit, "s");
  EXPECT_NEAR(*rows[5].difference(), 0.019, 1e-12);
  EXPECT_NEAR(*rows[5].relative_percent(), 2.0, 1e-9);
  EXPECT_NE(rows[5].where.find("950 ms"), std::string::npos);

  EXPECT_EQ(rows[6].quantity, "air_drag_force_in_flight");  // 5.4 against 6 N
  EXPECT_NEAR(*rows[6].difference(), -0.6, 1e-12);
  EXPECT_NEAR(*rows[6].relative_percent(), -10.0, 1e-9);

  EXPECT_EQ(rows[7].quantity, "apex_height");
  EXPECT_FALSE(rows[7].leap);
  EXPECT_EQ(rows[7].note, "not measured");
  EXPECT_EQ(rows[7].unit, "m");
}

TEST(Compare, ZeroReferenceHasNoRelativeDifference) {
  CompareRow r{"q", 0.5, 0.0, "m", "w", ""};
  EXPECT_NEAR(*r.difference(), 0.5, 1e-15);
  EXPECT_FALSE(r.relative_percent());
}

TEST(Compare, MarkdownTableRows) {
  const auto rows = compare_rows(read_json_file(kRun / "summary.json"),
                                 read_reference_csv(kRun / "reference.csv"));
  const std::string md = format_comparison(rows, true);
  EXPECT_EQ(md.rfind("| quantity | LEAP | reference | difference | relative | unit | where |\n", 0),
            0u);
  EXPECT_NE(md.find("| body_mass | 320 | 316 | +4 | +1.3% | kg | sec. 3.1 (rho_s = 1000 kg/m3); "
                    "318 and 320 kg "
                    "are also quoted in sec. 3.2 and 4 |\n"),
            std::string::npos);
  EXPECT_NE(md.find("| air_drag_force_in_flight | 5.4 | 6 | -0.6 | -10.0% | N | sec. 3.2 and 4: "
                    "\\|F_X\\| about 6 N"),
            std::string::npos);
  EXPECT_NE(md.find("| pitch_after_reentry | - | -10 | not reached | - | deg |"),
            std::string::npos);
  EXPECT_NE(md.find("| apex_height | - | 1.5 | not measured | - | m |"), std::string::npos);
}

TEST(Compare, WholeCommandAndMissingRun) {
  std::ostringstream out;
  EXPECT_EQ(compare_run(kRun, kRun / "reference.csv", false, out), 0);
  EXPECT_NE(out.str().find("vertical_velocity_initial"), std::string::npos);
  EXPECT_NE(out.str().find("not measured"), std::string::npos);
  EXPECT_NE(case_error([&] {
              compare_run(kRun / "absent", kRun / "reference.csv", false, out);
            }).find("summary.json"),
            std::string::npos);
}

TEST(Sweep, FlattensSummaryToDottedNumbers) {
  const auto n = flatten_numbers(read_json_file(kRun / "summary.json"));
  const std::map<std::string, double> expected = {
      {"body.mass_kg", 320.0},           {"body.volume_m3", 0.32},
      {"final.mass_drift", -2.5e-7},     {"final.mass_kg", 1500.0},
      {"jump.apex_height_m", 1.42},      {"jump.mean_air_force_N", 5.4},
      {"jump.surface_m", 0.0},           {"jump.time_at_ballistic_s", 1.25},
      {"jump.time_at_surface_s", 0.969}, {"jump.time_at_tI_plus_s", 1.14},
      {"jump.v_G_at_tI_plus_m_s", 6.56}, {"jump.v_G_initial_m_s", 3.9},
      {"simulated_time_s", 2.5},         {"steps", 1200.0}};
  EXPECT_EQ(n, expected);
}

TEST(Sweep, SplitsValuesAtTopLevelCommasOnly) {
  EXPECT_EQ(split_top_level("[0,3,0],[0,4,0]"), (std::vector<std::string>{"[0,3,0]", "[0,4,0]"}));
  EXPECT_EQ(split_top_level("1,2,3"), (std::vector<std::string>{"1", "2", "3"}));
  EXPECT_EQ(split_top_level(R"("a,b", 'c,d' ,{x = 1, y = [2, 3]})"),
            (std::vector<std::string>{"\"a,b\"", "'c,d'", "{x = 1, y = [2, 3]}"}));
  EXPECT_FALSE(case_error([] { split_top_level("[1,2"); }).empty());
  EXPECT_FALSE(case_error([] { split_top_level("1],2"); }).empty());
}

TEST(Sweep, RefusesBadVary) {
  const VariedKey v = parse_vary("body.velocity=[0,3,0],[0,4,0]");
  EXPECT_EQ(v.key, "body.velocity");
  EXPECT_EQ(v.values.size(), 2u);
  EXPECT_FALSE(case_error([] { parse_vary("body.velocity"); }).empty());   // no '='
  EXPECT_FALSE(case_error([] { parse_vary("=1,2"); }).empty());            // no key
  EXPECT_FALSE(case_error([] { parse_vary("a.b="); }).empty());            // no values
  EXPECT_FALSE(case_error([] { parse_vary("a.b=1,,2"); }).empty());        // an empty value
  EXPECT_FALSE(case_error([] { parse_vary("a.b=1,not toml"); }).empty());  // not a TOML value
}

TEST(Sweep, FirstKeyVariesSlowest) {
  const auto c = combinations({{"a", {"1", "2"}}, {"b", {"x", "y", "z"}}});
  const std::vector<std::vector<std::string>> expected = {{"1", "x"}, {"1", "y"}, {"1", "z"},
                                                          {"2", "x"}, {"2", "y"}, {"2", "z"}};
  EXPECT_EQ(c, expected);
  EXPECT_EQ(combinations({{"a", {"1"}}}).size(), 1u);
  EXPECT_TRUE(combinations({}).empty());
}

TEST(Sweep, CsvHasTheUnionOfNumbersInSortedOrder) {
  const fs::path dir = fs::temp_directory_path() / "leap_test_sweep_csv";
  fs::remove_all(dir);
  fs::create_directories(dir);
  SweepRun a;
  a.name = "run_0";
  a.values = {"[0,3,0]"};
  a.status = "done";
  a.numbers = {{"b", 2.5}, {"a.x", 1.5}};
  SweepRun b;
  b.name = "run_1";
  b.values = {"[0,4,0]"};
  b.exit_code = 3;
  b.status = "blow_up";
  b.numbers = {{"c", 7.5}, {"a.x", 0.25}};
  write_sweep_csv(dir / "sweep.csv", {{"body.velocity", {"[0,3,0]", "[0,4,0]"}}}, {a, b});
  EXPECT_EQ(read_all(dir / "sweep.csv"),
            "run,body.velocity,exit_code,status,a.x,b,c\n"
            "run_0,\"[0,3,0]\",0,done,1.5,2.5,\n"
            "run_1,\"[0,4,0]\",3,blow_up,0.25,,7.5\n");
  fs::remove_all(dir);
}

TEST(Sweep, RunsEveryCombinationAndGoesOnAfterAFailure) {
  const fs::path dir = fs::temp_directory_path() / "leap_test_sweep_runs";
  fs::remove_all(dir);
  std::vector<RunOptions> calls;
  // A stand-in for run_case: the second run blows up, the third refuses its input.
  const CaseRunner fake = [&](const fs::path& case_dir, const RunOptions& ro) {
    EXPECT_EQ(case_dir, fs::path("some_case"));
    calls.push_back(ro);
    const std::size_t k = calls.size() - 1;
    if (k == 2) throw CaseError("bad key");
    fs::create_directories(*ro.output);
    std::ofstream(*ro.output / "summary.json")
        << "{\"status\": \"" << (k == 1 ? "blow_up" : "done")
        << "\", \"jump\": {\"apex_height_m\": " << k << ".5}}\n";
    return k == 1 ? 3 : 0;
  };
  SweepOptions o;
  o.case_dir = "some_case";
  o.vary = {"a.x=1,2", "b.y=[0,3,0],[0,4,0]"};
  o.output = dir;
  o.overrides = {"c.z=5"};
  o.preset = "coarse";
  o.until = 0.5;
  o.plot = false;
  std::ostringstream out, err;
  EXPECT_EQ(run_sweep(o, out, err, fake), 1);
  ASSERT_EQ(calls.size(), 4u);
  EXPECT_EQ(*calls[1].output, dir / "run_1");
  EXPECT_EQ(calls[1].overrides, (std::vector<std::string>{"c.z=5", "a.x=1", "b.y=[0,4,0]"}));
  EXPECT_EQ(calls[2].overrides, (std::vector<std::string>{"c.z=5", "a.x=2", "b.y=[0,3,0]"}));
  EXPECT_EQ(*calls[3].preset, "coarse");
  EXPECT_DOUBLE_EQ(*calls[3].until, 0.5);
  EXPECT_FALSE(calls[3].steps);
  EXPECT_EQ(read_all(dir / "sweep.csv"),
            "run,a.x,b.y,exit_code,status,jump.apex_height_m\n"
            "run_0,1,\"[0,3,0]\",0,done,0.5\n"
            "run_1,1,\"[0,4,0]\",3,blow_up,1.5\n"
            "run_2,2,\"[0,3,0]\",2,error: bad key,\n"
            "run_3,2,\"[0,4,0]\",0,done,3.5\n");
  EXPECT_NE(out.str().find("run_3  a.x=2  b.y=[0,4,0]"), std::string::npos);  // the plan
  fs::remove_all(dir);
}

TEST(Sweep, StopsAfterARunStoppedBySignal) {
  const fs::path dir = fs::temp_directory_path() / "leap_test_sweep_stop";
  fs::remove_all(dir);
  int calls = 0;
  const CaseRunner fake = [&](const fs::path&, const RunOptions&) {
    return ++calls == 2 ? 130 : 0;
  };
  SweepOptions o;
  o.case_dir = "some_case";
  o.vary = {"a.x=1,2,3,4"};
  o.output = dir;
  o.plot = false;
  std::ostringstream out, err;
  EXPECT_EQ(run_sweep(o, out, err, fake), 1);
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(read_all(dir / "sweep.csv"),
            "run,a.x,exit_code,status\n"
            "run_0,1,0,no summary.json\n"
            "run_1,2,130,no summary.json\n");
  fs::remove_all(dir);
}

TEST(Sweep, RefusesBeforeRunningAnything) {
  int calls = 0;
  const CaseRunner fake = [&](const fs::path&, const RunOptions&) { return ++calls, 0; };
  std::ostringstream out, err;
  SweepOptions none;
  none.case_dir = "some_case";
  EXPECT_FALSE(case_error([&] { run_sweep(none, out, err, fake); }).empty());
  SweepOptions no_eq = none;
  no_eq.vary = {"a.x=1,2", "b.y"};
  EXPECT_FALSE(case_error([&] { run_sweep(no_eq, out, err, fake); }).empty());
  SweepOptions twice = none;
  twice.vary = {"a.x=1,2", "a.x=3"};
  EXPECT_FALSE(case_error([&] { run_sweep(twice, out, err, fake); }).empty());
  EXPECT_EQ(calls, 0);
}
