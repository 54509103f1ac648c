// MuJoCo's messages taken off stdout: a MessageSink collects warnings once each, turns errors
// into InputError, and gives the previous handlers back.
#include "armkin/mujoco/messages.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "armkin/error.hpp"
#include "armkin/mujoco/model.hpp"
#include "mujoco_fixture.hpp"

namespace armkin::mj {
namespace {

TEST(MessageSink, CollectsTheParsersNanWarningOnce) {
  const std::string path = test::write_temp_xml(
      "<mujoco><worldbody><geom size='0.1' rgba='nan 0 0 1'/><geom size='0.1' pos='1 0 0' rgba='nan 1 0 1'/>"
      "</worldbody></mujoco>");
  MessageSink sink;
  testing::internal::CaptureStdout();
  ModelPtr m = load_model(path);
  ModelPtr again = load_model(path);
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");  // nothing reached stdout
  ASSERT_TRUE(m);
  const auto w = sink.warnings();
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("NaN"), std::string::npos) << w[0];
  EXPECT_EQ(w[0].find('\n'), std::string::npos);
  sink.clear();
  EXPECT_TRUE(sink.warnings().empty());
}

TEST(MessageSink, ErrorsThrowInputErrorAndHandlersAreRestored) {
  void (*warning_before)(const char*) = mju_user_warning;
  void (*error_before)(const char*) = mju_user_error;
  {
    MessageSink sink;
    EXPECT_NE(mju_user_warning, warning_before);
    try {
      mju_error("something broke\nbadly");
      ADD_FAILURE() << "mju_error returned";
    } catch (const InputError& e) {
      EXPECT_STREQ(e.what(), "MuJoCo error: something broke badly");
    }
    {
      MessageSink inner;  // a nested sink takes over, then hands back
      mju_warning("inner");
      EXPECT_EQ(inner.warnings().size(), 1u);
    }
    mju_warning("outer");
    ASSERT_EQ(sink.warnings().size(), 1u);
    EXPECT_EQ(sink.warnings()[0], "outer");
  }
  EXPECT_EQ(mju_user_warning, warning_before);
  EXPECT_EQ(mju_user_error, error_before);
}

TEST(MessageSink, OneLine) {
  EXPECT_EQ(one_line("  a\n\tb  \r\n c "), "a b c");
  EXPECT_EQ(one_line("\n\n"), "");
}

}  // namespace
}  // namespace armkin::mj
