// The JSON writer of the machine-readable outputs (io/json.hpp, on nlohmann/json): the layout
// docs/json.md describes, doubles that read back exactly, and no NaN or infinity in the output;
// and the strictness of the parser the CLI tests read the output with (support.hpp).
#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "support.hpp"
#include "terramech/error.hpp"
#include "terramech/io/json.hpp"

using Catch::Matchers::Contains;
namespace json = terramech::json;

namespace {

// The bits of a double, so that -0.0 and 0.0 differ.
std::uint64_t bits(double x) {
  return std::bit_cast<std::uint64_t>(x);
}

// The text of `v` as written, without the final newline.
std::string text(const json::Value& v) {
  std::string s = json::dump(v);
  REQUIRE(!s.empty());
  REQUIRE(s.back() == '\n');
  s.pop_back();
  return s;
}

}  // namespace

TEST_CASE("doubles written to JSON read back to the same bits") {
  // Values whose text is easy to get wrong: not exactly representable, the smallest subnormal,
  // the largest double, negative zero, past the exponent switch, and an integral value beyond
  // 2^53 (123456789012345680 is the shortest decimal of the double nearest 123456789012345678).
  const std::vector<double> awkward{0.1,
                                    1.0 / 3.0,
                                    5e-324,
                                    1.7976931348623157e308,
                                    -0.0,
                                    1e21,
                                    123456789012345680.0,
                                    2.0,
                                    -2.5e-310,
                                    std::numeric_limits<double>::min(),
                                    0.30000000000000004,
                                    9007199254740993.0};
  for (const double x : awkward) {
    INFO(x);
    // Read back with strtod, which shares nothing with the writer.
    const std::string alone = text(json::Value(x));
    CHECK(bits(std::strtod(alone.c_str(), nullptr)) == bits(x));
    // And inside an object and an array, through nlohmann/json's parser.
    json::Object o = json::object();
    o.emplace_back("x", x);
    o.emplace_back("items", json::Array{x, x});
    const auto back = json::Value::parse(json::dump(std::move(o)));
    CHECK(bits(back.at("x").get<double>()) == bits(x));
    CHECK(bits(back.at("items").at(1).get<double>()) == bits(x));
  }
}

TEST_CASE("an integral double is written with a decimal point and a count without") {
  // docs/json.md: 2.0 is a double, 2 a count; both read back as the number 2.
  CHECK(text(json::Value(2.0)) == "2.0");
  CHECK(text(json::Value(0.0)) == "0.0");
  CHECK(text(json::Value(std::size_t{2})) == "2");
  CHECK(text(json::Value(-3)) == "-3");
}

TEST_CASE("a non-finite number throws instead of reaching the output") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const double bad : {nan, inf, -inf}) {
    INFO(bad);
    CHECK_THROWS_AS(json::dump(json::Value(bad)), terramech::InputError);
    // Deep inside a document, as a report would carry it.
    json::Object inner = json::object();
    inner.emplace_back("ok", 1.0);
    inner.emplace_back("bad", bad);
    json::Object outer = json::object();
    outer.emplace_back("cases", json::Array{json::Value(nullptr), json::Value(std::move(inner))});
    const json::Value doc(std::move(outer));
    CHECK_THROWS_WITH(json::dump(doc), Contains("not finite"));
    std::string streamed;
    CHECK_THROWS_AS(json::dump_to(streamed, doc, 1), terramech::InputError);
    CHECK_THROWS_AS(json::require_finite(doc), terramech::InputError);
  }
  CHECK_NOTHROW(json::require_finite(json::Value(json::Array{1.0, "inf", nullptr})));
}

TEST_CASE("objects keep insertion order with two spaces per level and empty containers inline") {
  json::Object o = json::object();
  o.emplace_back("zeta", 1);
  o.emplace_back("alpha", json::Array{1.5, "x"});
  o.emplace_back("empty_object", json::object());
  o.emplace_back("empty_array", json::Array{});
  o.emplace_back("nothing", nullptr);
  o.emplace_back("yes", true);
  // The layout of docs/json.md's examples and of the writer this one replaced, by hand.
  const std::string expected =
      "{\n"
      "  \"zeta\": 1,\n"
      "  \"alpha\": [\n"
      "    1.5,\n"
      "    \"x\"\n"
      "  ],\n"
      "  \"empty_object\": {},\n"
      "  \"empty_array\": [],\n"
      "  \"nothing\": null,\n"
      "  \"yes\": true\n"
      "}\n";
  CHECK(json::dump(std::move(o)) == expected);
}

TEST_CASE("streaming the items of an array writes what dumping the whole array writes") {
  json::Array items;
  for (int k = 0; k < 3; ++k) {
    json::Object item = json::object();
    item.emplace_back("k", k);
    item.emplace_back("nested", json::Array{json::Value(json::object()), 0.5 * k});
    items.emplace_back(std::move(item));
  }
  std::string streamed = "[";
  for (std::size_t k = 0; k < items.size(); ++k) {
    streamed += k == 0 ? "\n  " : ",\n  ";
    json::dump_to(streamed, items[k], 1);
  }
  streamed += "\n]\n";
  CHECK(streamed == json::dump(json::Value(items)));
  // At level 0 it is dump() without the final newline.
  std::string alone;
  json::dump_to(alone, items[2], 0);
  CHECK(alone + "\n" == json::dump(items[2]));
}

TEST_CASE("strings are escaped, and bytes that are not UTF-8 become U+FFFD") {
  CHECK(text(json::Value("a\"b\\c\nd\te\x01")) == "\"a\\\"b\\\\c\\nd\\te\\u0001\"");
  CHECK(text(json::Value("caf\xc3\xa9")) == "\"caf\xc3\xa9\"");  // UTF-8 stays as it is
  CHECK(text(json::Value("ab\xff")) == "\"ab\xef\xbf\xbd\"");
}

TEST_CASE("the tests' parser is strict: duplicate keys, NaN, trailing text are errors") {
  // test_support::parse_json reads every document the CLI tests check.
  CHECK(test_support::parse_json("{\"a\": {\"b\": 1}, \"b\": [1, {\"b\": 2}]}").at("b").size() ==
        2);
  CHECK_THROWS_WITH(test_support::parse_json("{\"a\": 1, \"a\": 2}"), Contains("duplicate key a"));
  CHECK_THROWS_WITH(test_support::parse_json("[{\"x\": {\"a\": 1, \"a\": 1}}]"),
                    Contains("duplicate key a"));
  CHECK_THROWS(test_support::parse_json("{\"a\": NaN}"));
  CHECK_THROWS(test_support::parse_json("[Infinity]"));
  CHECK_THROWS(test_support::parse_json("[1e999]"));
  CHECK_THROWS(test_support::parse_json("{} {}"));
  CHECK_THROWS(test_support::parse_json("[\"a\nb\"]"));  // a raw control character in a string
}
