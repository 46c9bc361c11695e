// JSON in error messages and in outputs (issue 16): a value is described with a bounded depth
// and length, however deep it is, and every JSON text written is valid UTF-8.
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/utf8.h"
#include "core/json_reader.h"
#include "io/preset.h"

namespace glow {
namespace {

std::string errorOf(const std::string& text) {
  try {
    parsePreset(text, "p.json", ".");
    return "";
  } catch (const GlowError& e) {
    return e.what();
  }
}

TEST(JsonOutput, DeepAndLongValuesAreDescribedBriefly) {
  const std::string head = R"({"format": "glow-preset", "version": 1, "camera": )";
  const std::string deep = errorOf(head + std::string(200000, '[') + std::string(200000, ']') + "}");
  EXPECT_EQ(deep, "p.json: $.camera: expected an object, got [[[...]]]");
  std::string wide = "[";
  for (int i = 0; i < 100000; ++i) wide += (i ? "," : "") + std::to_string(i);
  const std::string longArray = errorOf(head + wide + "]}");
  EXPECT_LE(longArray.size(), 120u) << longArray;
  EXPECT_NE(longArray.find("got [0,1,2,3,"), std::string::npos) << longArray;
  const std::string text = errorOf(head + "\"" + std::string(100000, 'a') + "\"}");
  EXPECT_LE(text.size(), 120u);
  // Cut inside multi-byte characters: the message stays valid UTF-8.
  std::string snow = "\"";
  for (int i = 0; i < 50; ++i) snow += "\xe2\x98\x83";
  EXPECT_TRUE(isValidUtf8(errorOf(head + snow + "\"}")));
}

TEST(JsonOutput, InvalidUtf8NeverMakesAWriterThrow) {
  const Json j = {{"path", std::string("mesh\xff\xfe.ply")}};
  const std::string out = toJsonText(j);
  EXPECT_TRUE(isValidUtf8(out));
  EXPECT_NO_THROW(Json::parse(out));
}

TEST(JsonOutput, Utf8IsCheckedAndEscapedExactly) {
  EXPECT_TRUE(isValidUtf8("plain \xc3\xa9 \xe2\x98\x83 \xf0\x9f\x94\xa5"));
  for (const char* bad : {"\xff", "\xc0\xaf", "\xe0\x80\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80", "\xe2\x98", "\x80"})
    EXPECT_FALSE(isValidUtf8(bad)) << escapeInvalidUtf8(bad);
  EXPECT_EQ(escapeInvalidUtf8("a\xffz\xc3\xa9"), "a\\xffz\xc3\xa9");
  EXPECT_EQ(escapeInvalidUtf8("\xe2\x98"), "\\xe2\\x98");
}

TEST(JsonOutput, APresetCannotBeSavedWithAPathThatIsNotUtf8) {
  Scene scene;
  SceneMesh m;
  m.source = MeshFile{"/tmp/mesh\xff.obj"};
  scene.meshes.push_back(m);
  try {
    savePreset(scene, "/tmp/never_written.json");
    FAIL() << "saved";
  } catch (const GlowError& e) {
    EXPECT_NE(std::string(e.what()).find("$.meshes[0].source.file: the path /tmp/mesh\\xff.obj is not valid UTF-8"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists("/tmp/never_written.json"));
}

}  // namespace
}  // namespace glow
