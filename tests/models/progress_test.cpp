// The progress reporter: the bar's text (rate and ETA from closed-form counts) and silence when
// CI is set or stderr is not a terminal.
#include "graspkit/models/progress.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

using graspkit::Progress;

TEST(Progress, RenderShowsCountsRateAndEta) {
  // 25 of 100 in 5 s: 5/s, 75 left → ETA 15 s; the bar is a quarter full.
  EXPECT_EQ(Progress::Render("trials", 25, 100, 5.0, 20), "trials [#####---------------] 25/100  5.0/s  ETA 15s");
  EXPECT_EQ(Progress::Render("x", 0, 10, 0.0, 4), "x [----] 0/10  0.0/s  ETA 0s");
  EXPECT_EQ(Progress::Render("x", 10, 10, 2.0, 4), "x [####] 10/10  5.0/s  ETA 0s");
  // Over-counting and an empty total never overflow the bar.
  EXPECT_EQ(Progress::Render("x", 12, 10, 1.0, 4), "x [####] 12/10  12.0/s  ETA 0s");
  EXPECT_EQ(Progress::Render("x", 0, 0, 1.0, 4), "x [####] 0/0  0.0/s  ETA 0s");
}

TEST(Progress, SilentWhenCiIsSet) {
  const char* old = std::getenv("CI");
  const std::string saved = old ? old : "";
  ::setenv("CI", "true", 1);
  EXPECT_FALSE(Progress::ShouldShow());
  Progress p("quiet", 10);
  EXPECT_FALSE(p.enabled());
  p.Tick(3);
  EXPECT_EQ(p.done(), 3u);
  if (old) ::setenv("CI", saved.c_str(), 1);
  else ::unsetenv("CI");
}

TEST(Progress, TickIsThreadSafe) {
  Progress p("threads", 4000, 0);
  std::vector<std::thread> ts;
  for (int k = 0; k < 4; ++k)
    ts.emplace_back([&] {
      for (int i = 0; i < 1000; ++i) p.Tick();
    });
  for (auto& t : ts) t.join();
  EXPECT_EQ(p.done(), 4000u);
}
