// Config reading: defaults, unknown keys, type and range errors with file, line and key.
#include "lrwalk/core/config.hpp"

#include <gtest/gtest.h>

#include "lrwalk/model2d/integrator.hpp"

namespace lrwalk {
namespace {

struct Inner {
  double dt_s = 0.5;
  int count = 3;
  template <class V>
  void visit(V& v) {
    v("dt", dt_s, above(0, "s"));
    v("count", count, between(1, 10));
  }
};
struct Outer {
  Inner inner;
  bool flag = false;
  std::string name = "x";
  std::array<double, 3> xyz = {1, 2, 3};
  model2d::IntegratorMethod method = model2d::IntegratorMethod::euler;
  template <class V>
  void visit(V& v) {
    v("inner", inner);
    v("flag", flag);
    v("name", name);
    v("xyz", xyz);
    v("method", method);
  }
};

std::string error_of(const std::string& yaml, std::vector<std::string> overrides = {}) {
  try {
    YamlDoc doc = parse_yaml_text(yaml, "test.yaml");
    for (auto& o : overrides) apply_override(doc, o);
    (void)read_config<Outer>(doc);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, DefaultsWhenSilent) {
  const Outer o = read_config<Outer>(parse_yaml_text("{}", "t"));
  EXPECT_EQ(o.inner.dt_s, 0.5);
  EXPECT_EQ(o.inner.count, 3);
  EXPECT_EQ(o.name, "x");
}

TEST(Config, ReadsValues) {
  const Outer o = read_config<Outer>(parse_yaml_text(
      "inner: {dt: 0.25, count: 7}\nflag: true\nname: abc\nxyz: [4, 5, 6]\nmethod: rk4\n", "t"));
  EXPECT_EQ(o.inner.dt_s, 0.25);
  EXPECT_EQ(o.inner.count, 7);
  EXPECT_TRUE(o.flag);
  EXPECT_EQ(o.name, "abc");
  EXPECT_EQ(o.xyz[2], 6.0);
  EXPECT_EQ(o.method, model2d::IntegratorMethod::rk4);
}

TEST(Config, UnknownKeyNamesFileLineAndKey) {
  const std::string e = error_of("flag: true\ninner:\n  dt: 0.1\n  dtt: 0.2\n");
  EXPECT_NE(e.find("test.yaml:4"), std::string::npos) << e;
  EXPECT_NE(e.find("inner.dtt"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
}

TEST(Config, WrongTypeNamesExpectedAndActual) {
  const std::string e = error_of("inner:\n  dt: fast\n");
  EXPECT_NE(e.find("test.yaml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("inner.dt"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number in > 0 s"), std::string::npos) << e;
  EXPECT_NE(e.find("'fast'"), std::string::npos) << e;
}

TEST(Config, OutOfRange) {
  const std::string e = error_of("inner: {count: 11}\n");
  EXPECT_NE(e.find("inner.count"), std::string::npos) << e;
  EXPECT_NE(e.find("[1, 10]"), std::string::npos) << e;
  EXPECT_NE(error_of("inner: {count: 2.5}\n").find("an integer"), std::string::npos);
}

TEST(Config, WrongListLengthAndEnum) {
  EXPECT_NE(error_of("xyz: [1, 2]\n").find("a list of 3 values"), std::string::npos);
  const std::string e = error_of("method: leapfrog\n");
  EXPECT_NE(e.find("one of euler | semi_implicit_euler | rk4"), std::string::npos) << e;
}

TEST(Config, SyntaxErrorHasLine) {
  const std::string e = error_of("a: [1, 2\nb: 3\n");
  EXPECT_NE(e.find("test.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("valid YAML"), std::string::npos) << e;
}

TEST(Config, OverridesApplyAndAreNamedInErrors) {
  YamlDoc doc = parse_yaml_text("inner: {dt: 0.1}\n", "t");
  apply_override(doc, "inner.dt=0.125");
  apply_override(doc, "inner.count=9");
  apply_override(doc, "xyz=[7, 8, 9]");
  const Outer o = read_config<Outer>(doc);
  EXPECT_EQ(o.inner.dt_s, 0.125);
  EXPECT_EQ(o.inner.count, 9);
  EXPECT_EQ(o.xyz[0], 7.0);
  const std::string e = error_of("{}", {"inner.dt=-1"});
  EXPECT_NE(e.find("--set inner.dt"), std::string::npos) << e;
  EXPECT_NE(error_of("{}", {"nokey"}).find("KEY=VALUE"), std::string::npos);
  EXPECT_NE(error_of("{}", {"inner.bogus=1"}).find("unknown key"), std::string::npos);
}

TEST(Config, ExactlyOneNonEmptyDocument) {
  // empty, only comments, a bare '---', and text YAML reads as no value (a leading ',') are errors
  for (const char* text : {"", "  \n", "# only a comment\n", "---\n", ",", ",\nflag: true\n",
                           ",\x01\x02garbage"}) {
    const std::string e = error_of(text);
    EXPECT_NE(e.find("test.yaml"), std::string::npos) << e;
    EXPECT_NE(e.find("expected a YAML document"), std::string::npos) << "'" << text << "': " << e;
  }
  for (const char* text : {"flag: true\n---\nflag: false\n", "flag: true\n...\nname: y\n",
                           "flag: true\n--- \n"}) {
    const std::string e = error_of(text);
    EXPECT_NE(e.find("exactly one YAML document"), std::string::npos) << e;
  }
  EXPECT_EQ(error_of("flag: true\n...\n"), "");  // an explicit end is one document
}

TEST(Config, DuplicateKeysAtAnyDepthAreLocated) {
  std::string e = error_of("flag: true\nname: a\nflag: false\n");
  EXPECT_NE(e.find("test.yaml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("key 'flag'"), std::string::npos) << e;
  EXPECT_NE(e.find("first given at line 1"), std::string::npos) << e;
  e = error_of("inner:\n  dt: 0.1\n  count: 2\n  dt: 0.2\n");
  EXPECT_NE(e.find("test.yaml:4"), std::string::npos) << e;
  EXPECT_NE(e.find("key 'inner.dt'"), std::string::npos) << e;
  e = error_of("inner: {count: 2, count: 3}\n");
  EXPECT_NE(e.find("key 'inner.count'"), std::string::npos) << e;
  e = error_of("stages:\n  - {a: 1}\n  - {b: 1, b: 2}\n");
  EXPECT_NE(e.find("key 'stages[1].b'"), std::string::npos) << e;
  // the same key in two different maps is fine
  EXPECT_EQ(error_of("inner: {count: 2}\nflag: true\nxyz: [1, 2, 3]\n"), "");
}

TEST(Config, KeysMustBePlainScalars) {
  for (const char* text : {"? [a, b]\n: 1\n", "? {a: 1}\n: 1\n", "flag: &f true\n*f : 1\n"}) {
    const std::string e = error_of(text);
    EXPECT_NE(e.find("a plain key"), std::string::npos) << text << ": " << e;
  }
}

TEST(Config, AliasesAreReadButAnAliasBombIsRefused) {
  // an ordinary alias works
  const Outer o = read_config<Outer>(parse_yaml_text("name: &n abc\ninner: {count: 2}\n", "t"));
  EXPECT_EQ(o.name, "abc");
  // nine levels of ten aliases stand for 10^9 values
  std::string bomb = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int k = 1; k <= 9; ++k) {
    bomb += "a" + std::to_string(k) + ": &a" + std::to_string(k) + " [";
    for (int j = 0; j < 10; ++j) bomb += (j ? ", *a" : "*a") + std::to_string(k - 1);
    bomb += "]\n";
  }
  const std::string e = error_of(bomb);
  EXPECT_NE(e.find("at most 1000000 values"), std::string::npos) << e;
}

TEST(Config, SetValueMustBeOneValue) {
  for (const char* o : {"name=", "name=  ", "name=,", "name=a: 1\n---\nb: 2", "inner={count: 1, count: 2}"}) {
    const std::string e = error_of("{}", {o});
    EXPECT_NE(e.find("--set"), std::string::npos) << o << ": " << e;
    EXPECT_NE(e.find("one YAML value"), std::string::npos) << o << ": " << e;
  }
  // an explicit null unsets (the default applies)
  EXPECT_EQ(error_of("name: y\n", {"name=~"}), "");
  YamlDoc doc = parse_yaml_text("name: y\n", "t");
  apply_override(doc, "name=null");
  EXPECT_EQ(read_config<Outer>(doc).name, "x");
}

TEST(Config, WriteThenReadRoundTrips) {
  Outer o;
  o.inner.dt_s = 1.0 / 3.0;
  o.flag = true;
  o.method = model2d::IntegratorMethod::semi_implicit_euler;
  const std::string text = write_config(o);
  const Outer back = read_config<Outer>(parse_yaml_text(text, "written"));
  EXPECT_EQ(back.inner.dt_s, o.inner.dt_s);  // bit-exact
  EXPECT_EQ(back.flag, true);
  EXPECT_EQ(back.method, o.method);
  EXPECT_EQ(back.xyz, o.xyz);
}

}  // namespace
}  // namespace lrwalk
