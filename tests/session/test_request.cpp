// The session's request parser: every line is a request or an InputError whose message names the
// field and the actual problem.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "mlei/core/error.hpp"
#include "mlei/session/request.hpp"

using namespace mlei;
using session::Op;
using session::parse_request;

namespace {

// The message parse_request throws for `line` (a session of 2 priors); fails the test if it accepts.
std::string error_of(const std::string& line) {
  try {
    parse_request(line, 2);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << line;
  return "";
}

#define EXPECT_CONTAINS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

}  // namespace

TEST(SessionRequest, ValidRequests) {
  EXPECT_EQ(parse_request(R"({"op":"ask"})", 2).op, Op::kAsk);
  EXPECT_EQ(parse_request(" {\"op\" : \"status\"}\r", 2).op, Op::kStatus);  // a CRLF client
  EXPECT_EQ(parse_request(R"({"op":"best"})", 2).op, Op::kBest);
  const session::Request t = parse_request(R"({"op":"tell","id":3,"reward":-1.5e-3})", 2);
  EXPECT_EQ(t.op, Op::kTell);
  EXPECT_EQ(t.id, 3);
  EXPECT_EQ(t.reward, -1.5e-3);
  EXPECT_FALSE(t.has_predictions);
  ASSERT_EQ(t.predictions.size(), 2u);
  EXPECT_TRUE(std::isnan(t.predictions[0]) && std::isnan(t.predictions[1]));
  const session::Request p = parse_request(R"({"op":"tell","id":1,"reward":2,"predictions":[null,0.25]})", 2);
  EXPECT_TRUE(p.has_predictions);
  EXPECT_TRUE(std::isnan(p.predictions[0]));
  EXPECT_EQ(p.predictions[1], 0.25);
  EXPECT_FALSE(parse_request(R"({"op":"tell","id":1,"reward":2,"predictions":null})", 2).has_predictions);
  EXPECT_EQ(parse_request(R"({"op":"tell","id":1,"reward":1e-400})", 2).reward, 0.0);  // underflow is 0
}

// The issue's cases: NaN in a field that is not the reward, in predictions, and 1e400.
TEST(SessionRequest, NonFiniteNumbersNameTheirField) {
  const std::string nan_status = error_of(R"({"op":"status","k":NaN})");
  EXPECT_CONTAINS(nan_status, "field \"k\": NaN is not a JSON number");
  EXPECT_EQ(nan_status.find("reward"), std::string::npos);
  EXPECT_CONTAINS(error_of(R"({"op":"tell","id":1,"reward":2,"predictions":[1,NaN]})"),
                  "field \"predictions[1]\": NaN is not a JSON number");
  EXPECT_CONTAINS(error_of(R"({"op":"tell","id":2,"reward":-Infinity})"),
                  "field \"reward\": -Infinity is not a JSON number");
  EXPECT_CONTAINS(error_of(R"({"op":"tell","id":2,"reward":Infinity})"), "field \"reward\": Infinity is not");
  EXPECT_CONTAINS(error_of(R"({"op":"tell","id":2,"reward":nan})"), "nan is not a JSON number");
  const std::string overflow = error_of(R"({"op":"tell","id":1,"reward":1e400})");
  EXPECT_CONTAINS(overflow, "field \"reward\": the number 1e400 is too large for a double");
  EXPECT_EQ(overflow.find("malformed"), std::string::npos);
  EXPECT_CONTAINS(error_of(R"({"op":"tell","id":1,"reward":1,"predictions":[-2e999,null]})"),
                  "field \"predictions[0]\": the number -2e999 is too large");
}

TEST(SessionRequest, BytesThatAreNotUtf8AreNamedNotEchoed) {
  const std::string bad = error_of("{\"op\":\"status\",\"k\":\"\xff\"}");
  EXPECT_CONTAINS(bad, "field \"k\": the request is not UTF-8: byte 0xFF at column 21");
  EXPECT_EQ(bad.find('\xff'), std::string::npos);
  EXPECT_CONTAINS(error_of("\xc3\x28"), "not UTF-8: byte 0xC3 at column 1");  // a cut two-byte sequence
  EXPECT_CONTAINS(error_of("{\"op\":\"\xed\xa0\x80\"}"), "not UTF-8");        // a UTF-16 surrogate
  EXPECT_CONTAINS(error_of("{\"op\":\"\xc0\xaf\"}"), "not UTF-8");            // an overlong '/'
  // Well-formed UTF-8 is fine, and an unknown op made of it is named without mangling.
  EXPECT_CONTAINS(error_of("{\"op\":\"r\xc3\xa9sum\xc3\xa9\"}"), "unknown op 'r\xc3\xa9sum\xc3\xa9'");
  EXPECT_CONTAINS(error_of(std::string("{\"op\":\"a\0b\"}", 12)), "malformed JSON");  // a raw NUL byte
  EXPECT_EQ(session::printable("a\xff\n\x01z"), "a\\xFF\\n\\u0001z");
}

TEST(SessionRequest, EmptyAndMalformedLines) {
  EXPECT_CONTAINS(error_of(""), "empty request");
  EXPECT_CONTAINS(error_of("  \t\r"), "empty request");
  EXPECT_CONTAINS(error_of("{oops"), "malformed JSON: column 2");
  EXPECT_CONTAINS(error_of(R"({"op":"tell","id":1,"reward":})"), "malformed JSON in field \"reward\"");
  EXPECT_CONTAINS(error_of(R"({"op":"ask"} {"op":"ask"})"), "malformed JSON");  // two on one line
  EXPECT_CONTAINS(error_of("[1, 2]"), "a request is a JSON object");
  EXPECT_CONTAINS(error_of("\"ask\""), "a request is a JSON object");
  EXPECT_CONTAINS(error_of("{}"), "needs an \"op\"");
  EXPECT_CONTAINS(error_of(R"({"op":3})"), "field \"op\" must be a string");
  EXPECT_CONTAINS(error_of(R"({"op":"fly"})"), "unknown op 'fly'");
  EXPECT_CONTAINS(error_of(std::string(100, '[') + std::string(100, ']')), "nested deeper than 16 levels");
}

TEST(SessionRequest, FieldsAreCheckedNotGuessed) {
  EXPECT_CONTAINS(error_of(R"({"op":"tell","id":1,"reward":1,"reward":2})"), "field \"reward\": given twice");
  EXPECT_CONTAINS(error_of(R"({"op":"tell","id":1,"reward":1,"prediction":[1,2]})"),
                  "unknown field \"prediction\" in a tell request");
  EXPECT_CONTAINS(error_of(R"({"op":"status","k":1})"), "unknown field \"k\" in a status request");
  EXPECT_CONTAINS(error_of(R"({"op":"tell","reward":1})"), "tell needs an integer \"id\"");
  EXPECT_CONTAINS(error_of(R"({"op":"tell","id":2.5,"reward":1})"), "field \"id\" must be an integer");
  // A 64-bit id would wrap around to trial 2 in an int: refused instead.
  EXPECT_CONTAINS(error_of(R"({"op":"tell","id":4294967298,"reward":1})"),
                  "field \"id\" is 4294967298, not a trial id");
  EXPECT_CONTAINS(error_of(R"({"op":"tell","id":0,"reward":1})"), "not a trial id");
  EXPECT_CONTAINS(error_of(R"({"op":"tell","id":-3,"reward":1})"), "not a trial id");
  EXPECT_CONTAINS(error_of(R"({"op":"tell","id":1})"), "tell needs a \"reward\"");
  EXPECT_CONTAINS(error_of(R"({"op":"tell","id":1,"reward":"high"})"), "field \"reward\" must be a finite number");
  EXPECT_CONTAINS(error_of(R"({"op":"tell","id":1,"reward":null})"), "field \"reward\" must be a finite number");
  EXPECT_CONTAINS(error_of(R"({"op":"tell","id":1,"reward":1,"predictions":[1]})"),
                  "field \"predictions\" must be an array of 2 numbers or nulls");
  EXPECT_CONTAINS(error_of(R"({"op":"tell","id":1,"reward":1,"predictions":[1,"x"]})"),
                  "field \"predictions[1]\" must be a finite number or null");
  // A value echoed in a message is short, whatever was sent.
  const std::string long_string = error_of(R"({"op":"tell","id":1,"reward":")" + std::string(5000, 'a') + "\"}");
  EXPECT_LT(long_string.size(), 200u);
}
