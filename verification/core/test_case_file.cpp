// Case-file validation: every malformed input gives one message naming the
// file, the key, the value and what is allowed.
#include "core/case_file.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace {
using namespace fsi;

CaseSchema schema() {
  CaseSchema s;
  s.add(string_key("case.type", "kind", std::nullopt, {"a", "b"})).required();
  s.add(string_key("case.name", "output name", "case")).file_name();
  s.add(real_key("material.E", "Young's modulus", "Pa", std::nullopt)).positive();
  s.add(real_key("material.nu", "Poisson ratio", "", 0.3)).open_range(-1.0, 0.5);
  s.add(integer_key("mesh.nx", "elements along x", 4)).range(1, 10000);
  s.add(real_array_key("gravity", "acceleration", "m/s^2", 3, std::vector<double>{0, 0, -9.81}));
  s.add(table_array_key("bc", "boundary conditions"));
  s.add(string_key("bc[].group", "group name", std::nullopt)).required();
  s.add(string_key("bc[].type", "kind", "clamped", {"clamped", "pinned"}));
  return s;
}

std::string error_of(const std::string& text) {
  try {
    CaseFile::parse(text, "t.toml", schema());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CaseFile, ReadsValuesAndDefaults) {
  const auto s = schema();
  const CaseFile c = CaseFile::parse(
      "[case]\ntype='a'\n[material]\nE=2e11\n[[bc]]\ngroup='root'\n[[bc]]\ngroup='tip'\ntype='pinned'\n",
      "t.toml", s);
  EXPECT_EQ(c.real("material.E"), 2e11);
  EXPECT_EQ(c.real("material.nu"), 0.3);
  EXPECT_EQ(c.integer("mesh.nx"), 4);
  EXPECT_EQ(c.reals("gravity").size(), 3u);
  const auto bcs = c.tables("bc");
  ASSERT_EQ(bcs.size(), 2u);
  EXPECT_EQ(bcs[0].string("type"), "clamped");
  EXPECT_EQ(bcs[1].string("type"), "pinned");
  EXPECT_EQ(bcs[1].display_path("type"), "bc[2].type");
}

TEST(CaseFile, IntegerAcceptedForReal) {
  const CaseFile c = CaseFile::parse("[case]\ntype='a'\n[material]\nE=200\n", "t.toml", schema());
  EXPECT_EQ(c.real("material.E"), 200.0);
}

TEST(CaseFile, ErrorsNameFileKeyValueAndAllowed) {
  auto e = error_of("[case]\ntype='a'\n[material]\nE=-1\n");
  EXPECT_NE(e.find("t.toml"), std::string::npos) << e;
  EXPECT_NE(e.find("material.E"), std::string::npos) << e;
  EXPECT_NE(e.find("-1"), std::string::npos) << e;
  EXPECT_NE(e.find("> 0"), std::string::npos) << e;

  e = error_of("[case]\ntype='a'\n[material]\nnu=0.5\n");
  EXPECT_NE(e.find("(-1, 0.5)"), std::string::npos) << e;

  e = error_of("[case]\ntype='a'\n[material]\nEE=1\n");
  EXPECT_NE(e.find("unknown key 'material.EE'"), std::string::npos) << e;
  EXPECT_NE(e.find("E, nu"), std::string::npos) << e;

  e = error_of("[case]\ntype='c'\n");
  EXPECT_NE(e.find("one of: a, b"), std::string::npos) << e;

  e = error_of("[case]\ntype='a'\n[mesh]\nnx='four'\n");
  EXPECT_NE(e.find("wrong type (string, expected integer)"), std::string::npos) << e;

  e = error_of("gravity=[0,1]\n[case]\ntype='a'\n");
  EXPECT_NE(e.find("expected 3 entries"), std::string::npos) << e;

  e = error_of("[case]\ntype='a'\n[[bc]]\ntype='pinned'\n");
  EXPECT_NE(e.find("bc[1].group"), std::string::npos) << e;

  e = error_of("[case]\ntype='a'\n[[bc]]\ngroup='x'\nkind=1\n");
  EXPECT_NE(e.find("unknown key 'bc[1].kind'"), std::string::npos) << e;

  e = error_of("[case\ntype='a'\n");
  EXPECT_NE(e.find("malformed TOML"), std::string::npos) << e;
}

TEST(CaseFile, MissingRequiredValueIsReportedOnAccess) {
  const CaseFile c = CaseFile::parse("[case]\ntype='a'\n", "t.toml", schema());
  try {
    (void)c.real("material.E");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("material.E"), std::string::npos);
  }
}

// case.name becomes part of output paths: only a plain file-name token may pass
// (issue 8 item 1: "../../ESCAPED" wrote two levels above the output folder).
TEST(CaseFile, FileNameKeysRefuseAnythingButAPlainToken) {
  for (const std::string& bad :
       {std::string("../../ESCAPED"), std::string(5000, 'a'), std::string("a/b"), std::string("a\\b"),
        std::string(""), std::string("."), std::string(".."), std::string("a b"), std::string("/abs")}) {
    const auto e = error_of("[case]\ntype='a'\nname='" + bad + "'\n");
    EXPECT_NE(e.find("key 'case.name'"), std::string::npos) << bad << ": " << e;
    EXPECT_NE(e.find("plain file name"), std::string::npos) << e;
    EXPECT_LT(e.size(), 600u) << "the message must not echo a 5000-character value in full";
  }
  for (const std::string& good : {std::string("a"), std::string("run-1_v2.0"), std::string(64, 'x')}) {
    const CaseFile c = CaseFile::parse("[case]\ntype='a'\nname='" + good + "'\n", "t.toml", schema());
    EXPECT_EQ(c.string("case.name"), good);
  }
  EXPECT_NE(error_of("[case]\ntype='a'\nname='" + std::string(65, 'x') + "'\n").find("case.name"),
            std::string::npos);
}

// Values are echoed as typed (shortest round-trip form), not with 17 digits.
TEST(CaseFile, EchoesNumbersInShortestRoundTripForm) {
  auto e = error_of("[case]\ntype='a'\n[material]\nnu=0.7\n");
  EXPECT_NE(e.find("= 0.7:"), std::string::npos) << e;
  EXPECT_EQ(e.find("0.69999"), std::string::npos) << e;
  e = error_of("gravity=[0.1, 0.7]\n[case]\ntype='a'\n");
  EXPECT_NE(e.find("[0.1, 0.7]"), std::string::npos) << e;
}

// An unclosed quote: toml++ only says "control characters ... prohibited";
// the message adds the offending line and what is probably wrong.
TEST(CaseFile, UnclosedQuoteNamesTheLineAndHints) {
  const auto e = error_of("[case]\ntype='a\n[material]\nE=1\n");
  EXPECT_NE(e.find("line 2"), std::string::npos) << e;
  EXPECT_NE(e.find("type='a"), std::string::npos) << e;
  EXPECT_NE(e.find("closing quote"), std::string::npos) << e;
}

std::string type_error_of(const std::string& text) {
  try {
    (void)CaseFile::choice_before_schema(text, "t.toml", "case.type", {"a", "b"});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The case type is read before its schema is known; its messages must still say
// what is wrong (issue 8 item 7: both said 'case.type' = "": unknown case type).
TEST(CaseFile, CaseTypeMissingOrOfWrongType) {
  auto e = type_error_of("");
  EXPECT_NE(e.find("missing required key 'case.type'"), std::string::npos) << e;
  EXPECT_NE(e.find("a, b"), std::string::npos) << e;
  e = type_error_of("[case]\ntype = 5\n");
  EXPECT_NE(e.find("key 'case.type' = 5: wrong type (integer, expected string)"), std::string::npos) << e;
  e = type_error_of("[case]\ntype = 'c'\n");
  EXPECT_NE(e.find("not an allowed value; allowed: one of: a, b"), std::string::npos) << e;
  e = type_error_of("[case]\ntype = 'a\n");
  EXPECT_NE(e.find("closing quote"), std::string::npos) << e;
  EXPECT_EQ(CaseFile::choice_before_schema("[case]\ntype = 'b'\n", "t.toml", "case.type", {"a", "b"}), "b");
}

}  // namespace
