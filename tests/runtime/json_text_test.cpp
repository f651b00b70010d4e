// The JSON artefacts' text: nlohmann's dump(2) layout with the shortest round-trip numbers.
#include "json_text.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cstring>
#include <random>

namespace taskgrasp::runtime::detail {
namespace {

TEST(JsonText, NumbersAreTheShortestThatParseBack) {
  // Printed with 17 digits by nlohmann's dump, found in grasp.json and path.json.
  EXPECT_EQ(nlohmann::ordered_json(-0.055167114787320753).dump(), "-0.055167114787320753");
  EXPECT_EQ(json_number(-0.055167114787320753), "-0.05516711478732075");
  EXPECT_EQ(json_number(3.1370427318186618), "3.137042731818662");
  EXPECT_EQ(json_number(0.26714401439002877), "0.2671440143900288");
  // nlohmann's layout otherwise: a decimal always, exponents past 15 digits or below 1e-4.
  for (const auto& [x, text] : std::vector<std::pair<double, std::string>>{
           {0.0, "0.0"}, {-0.0, "-0.0"}, {1.0, "1.0"}, {2.5, "2.5"}, {100000.0, "100000.0"}, {0.001, "0.001"},
           {0.0001, "0.0001"}, {1e-05, "1e-05"}, {1.5e-07, "1.5e-07"}, {1e14, "100000000000000.0"}, {1e15, "1e+15"},
           {-2.5e100, "-2.5e+100"}, {1e-300, "1e-300"}, {123456.789, "123456.789"}})
    EXPECT_EQ(json_number(x), text) << x;
  EXPECT_EQ(json_number(std::nan("")), "null");
}

TEST(JsonText, EveryNumberParsesBackBitExactlyAndIsNoLongerThanNeeded) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::uint64_t> bits;
  std::uniform_real_distribution<double> unit(-1e3, 1e3);
  for (int i = 0; i < 200000; ++i) {
    double x;
    const std::uint64_t b = bits(rng);
    std::memcpy(&x, &b, sizeof x);
    if (i % 2) x = unit(rng);  // the magnitudes of joint angles and millimetres, too
    if (!std::isfinite(x)) continue;
    const std::string t = json_number(x);
    EXPECT_EQ(nlohmann::ordered_json::parse(t).get<double>(), x) << t;
    // As many significant digits as the shortest round trip has.
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::scientific);
    const std::string shortest(buf, r.ptr);
    const auto significant = [](const std::string& s) {
      std::string d;
      for (char c : s.substr(0, s.find('e'))) if (std::isdigit(static_cast<unsigned char>(c))) d += c;
      d.erase(0, std::min(d.find_first_not_of('0'), d.size()));
      while (d.size() > 1 && d.back() == '0') d.pop_back();
      return d;
    };
    EXPECT_EQ(significant(t), significant(shortest)) << t << " vs " << shortest;
    // Where nlohmann found the shortest digits too, the text is nlohmann's.
    const std::string theirs = nlohmann::ordered_json(x).dump();
    if (significant(theirs) == significant(shortest)) {
      EXPECT_EQ(t, theirs);
    }
  }
}

TEST(JsonText, LaysOutAsNlohmannsDump) {
  nlohmann::ordered_json j;
  j["status"] = "feasible \"quoted\"\n";
  j["n"] = 3;
  j["empty_list"] = nlohmann::ordered_json::array();
  j["empty_map"] = nlohmann::ordered_json::object();
  j["list"] = {1.5, -2, true, nullptr, {{"a", 0.25}}};
  j["nested"] = {{"x", {{"y", std::vector<double>{1.0, 2.0}}}}};
  EXPECT_EQ(json_text(j), j.dump(2) + "\n");
}

}  // namespace
}  // namespace taskgrasp::runtime::detail
