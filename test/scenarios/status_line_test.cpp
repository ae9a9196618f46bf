// The StatusLine rule (scenarios/include/aerobull/scenarios/status_line.hpp): into a file or log,
// plain newline-terminated lines, at most one per interval unless a milestone; on a terminal one
// line redrawn with '\r'; nothing at all when disabled.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "aerobull/scenarios/status_line.hpp"

namespace aerobull::scenarios {
namespace {

TEST(StatusLine, IntoALogPlainLinesAtMilestonesAndNoCarriageReturn) {
  StatusLine line(/*enabled=*/true, /*live=*/false);
  testing::internal::CaptureStderr();
  ASSERT_TRUE(line.due());  // the first line is always due
  line.draw("first");
  EXPECT_FALSE(line.due()) << "a log gets at most one line per 5 s";
  EXPECT_TRUE(line.due(/*milestone=*/true));
  line.draw("phase 2");
  line.finish();
  const std::string out = testing::internal::GetCapturedStderr();
  EXPECT_EQ(out, "first\nphase 2\n");
}

TEST(StatusLine, OnATerminalOneLineRedrawnInPlace) {
  StatusLine line(/*enabled=*/true, /*live=*/true);
  testing::internal::CaptureStderr();
  line.draw("a");
  line.draw("b");
  line.finish();
  const std::string out = testing::internal::GetCapturedStderr();
  EXPECT_EQ(std::count(out.begin(), out.end(), '\r'), 2);
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << "one newline, at the end";
  EXPECT_FALSE(line.due()) << "redrawn at most every 0.25 s";
}

TEST(StatusLine, DisabledDrawsNothing) {
  StatusLine line(/*enabled=*/false, /*live=*/false);
  testing::internal::CaptureStderr();
  EXPECT_FALSE(line.due(/*milestone=*/true));
  line.draw("x");
  line.finish();
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

}  // namespace
}  // namespace aerobull::scenarios
