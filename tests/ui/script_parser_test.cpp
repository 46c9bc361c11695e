// The script language is parsed before any window opens: a mistake names the file and line.
#include "script/script_parser.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace glow::ui {
namespace {

std::string errorOf(const std::string& text) {
  try {
    parseScript(text, "s.script");
  } catch (const GlowError& e) {
    return e.what();
  }
  return "";
}

TEST(ScriptParser, ReadsCommandsAndKeepsSetValuesWhole) {
  const auto c = parseScript("# a comment\n\nset /render/width 480\nset /meshes/1/material {\"type\": \"diffuse\"}  # x\n"
                             "drag_orbit 12 -3.5 20\nexport out.exr 16 320x180\ndrag_mesh G 4 0 30\nquit\n",
                             "s.script");
  ASSERT_EQ(c.size(), 6u);
  EXPECT_EQ(c[0].line, 3u);
  EXPECT_EQ(c[0].words, (std::vector<std::string>{"set", "/render/width", "480"}));
  EXPECT_EQ(c[1].words[2], " {\"type\": \"diffuse\"}  ");
  EXPECT_EQ(c[2].name(), "drag_orbit");
  EXPECT_EQ(scriptNumber(c[2].words[2]), -3.5);
  EXPECT_EQ(scriptSize(c[3].words[3]).width, 320);
  EXPECT_EQ(scriptSize(c[3].words[3]).height, 180);
  EXPECT_EQ(c[4].words, (std::vector<std::string>{"drag_mesh", "G", "4", "0", "30"}));
  EXPECT_EQ(c[5].line, 8u);
}

TEST(ScriptParser, MistakesNameTheLineAndWhatWasExpected) {
  EXPECT_EQ(errorOf("quit\nfly away\n"), "s.script:2: unknown command \"fly\"");
  EXPECT_EQ(errorOf("wait_passes\n"), "s.script:1: \"wait_passes\" takes 1 argument, got 0");
  EXPECT_EQ(errorOf("wait_passes four\n"), "s.script:1: \"wait_passes\" argument 1: expected a whole number >= 0, got \"four\"");
  EXPECT_EQ(errorOf("export a.exr 4 640by480\n"),
            "s.script:1: \"export\" argument 3: expected WxH with W and H in [1, 16384], got \"640by480\"");
  EXPECT_EQ(errorOf("overlay maybe\n"), "s.script:1: \"overlay\" argument 1: expected on or off, got \"maybe\"");
  EXPECT_EQ(errorOf("wait_seconds nan\n"), "s.script:1: \"wait_seconds\" argument 1: expected a number, got \"nan\"");
  EXPECT_EQ(errorOf("undo now\n"), "s.script:1: \"undo\" takes 0 arguments, got 1");
  EXPECT_EQ(errorOf("drag_mesh X 1 0 5\n"), "s.script:1: \"drag_mesh\" argument 1: expected G, R or S, got \"X\"");
  EXPECT_NE(errorOf("export a.exr 4 0x480\n").find("expected WxH"), std::string::npos) << "a zero width";
}

}  // namespace
}  // namespace glow::ui
