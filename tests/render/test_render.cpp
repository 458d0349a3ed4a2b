// The renderer: OSMesa draws what it is told, the cascade scene fills blades and shades the
// field, plots and videos land on disk.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <tdflutter/render/cascade_scene.hpp>
#include <tdflutter/render/frame_sink.hpp>
#include <tdflutter/render/plot.hpp>

using namespace tdflutter;
namespace fs = std::filesystem;

TEST(Render, OffscreenContextDrawsAndReadsBackTopRowFirst) {
  render::offscreen_context gl(64, 32);
  glViewport(0, 0, 64, 32);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, 1, 0, 1, -1, 1);
  glColor3f(1, 0, 0);  // a red rectangle over the upper half (y > 0.5)
  glBegin(GL_QUADS);
  glVertex2d(0, 0.5);
  glVertex2d(1, 0.5);
  glVertex2d(1, 1);
  glVertex2d(0, 1);
  glEnd();
  const cv::Mat image = gl.read();
  ASSERT_EQ(image.rows, 32);
  ASSERT_EQ(image.cols, 64);
  EXPECT_EQ(image.at<cv::Vec3b>(4, 30), cv::Vec3b(0, 0, 255)) << "BGR red at the top";
  EXPECT_EQ(image.at<cv::Vec3b>(28, 30), cv::Vec3b(255, 255, 255)) << "white at the bottom";
  EXPECT_FALSE(render::offscreen_context::renderer().empty());
}

TEST(Render, NiceTicksAreRoundAndCoverTheRange) {
  const auto t = render::nice_ticks(-0.0013, 0.0042, 6);
  ASSERT_GE(t.size(), 4u);
  EXPECT_NEAR(t[1] - t[0], 0.001, 1e-15);
  EXPECT_GE(t.front(), -0.0013);
  EXPECT_LE(t.back(), 0.0042);
  EXPECT_TRUE(render::nice_ticks(1.0, 1.0).empty());
}

TEST(Render, CascadeFrameFillsBladesShadesTheFieldAndIsAntiAliased) {
  // A synthetic passage: a rectangle grid around a "blade" along j = 0, value = x.
  render::passage_snapshot p;
  const int ni = 41, nj = 9;
  p.x.resize(ni, nj);
  p.y.resize(ni, nj);
  p.value.resize(ni, nj);
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      const double s = static_cast<double>(i) / (ni - 1);
      p.x(i, j) = 2.0 * s - 0.5;
      p.y(i, j) = (i < ni / 2 ? -1.0 : 1.0) * (0.01 + 0.15 * j / (nj - 1.0)) * std::sin(3.14159 * s);
      p.value(i, j) = p.x(i, j);
    }
  p.trailing_edge_lower = 0;
  p.trailing_edge_upper = ni - 1;
  render::cascade_frame f;
  f.tau = 1.25;
  f.passages = {p};
  render::scene_settings s;
  s.width = 320;
  s.height = 180;
  s.blades_shown = 2;
  s.gap = 0.4;
  s.range = {-0.5, 1.5};
  render::cascade_renderer r(s);
  const cv::Mat image = r.render(f);
  ASSERT_EQ(image.cols, 320);
  ASSERT_EQ(image.rows, 180);
  // Colours present: the cold end (blue > red) and the warm end (red > blue), and the bar.
  int cold = 0, warm = 0, grey_levels = 0;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      const auto c = image.at<cv::Vec3b>(y, x);
      cold += c[0] > c[2] + 60;
      warm += c[2] > c[0] + 60;
      grey_levels += c[0] == c[1] && c[1] == c[2] && c[0] > 10 && c[0] < 245;  // filtered edges
    }
  EXPECT_GT(cold, 500);
  EXPECT_GT(warm, 500);
  EXPECT_GT(grey_levels, 0) << "the 2x supersampling leaves intermediate (anti-aliased) shades";
}

TEST(Render, PlotAndVideoFilesAreWritten) {
  const fs::path dir = fs::temp_directory_path() / "tdflutter_render_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  render::plot p("test", "x", "y");
  render::series s{"sine", {}, {}, render::series_colour(0), render::line_style::dashed, 2};
  for (int k = 0; k < 200; ++k) s.x.push_back(k * 0.05), s.y.push_back(std::sin(k * 0.05));
  p.add(s).reference_y(0.0).reference_x(3.0).note("a note");
  p.save(dir / "plot.png");
  EXPECT_GT(fs::file_size(dir / "plot.png"), 5000u);
  EXPECT_THROW(p.add({"bad", {1.0}, {}, {}, render::line_style::solid, 1}), invalid_input);
  render::frame_sink sink(dir / "frames", "movie", 10.0);
  for (int n = 0; n < 10; ++n) sink.write(cv::Mat(72, 128, CV_8UC3, cv::Scalar(25 * n, 0, 255 - 25 * n)));
  sink.close();
  EXPECT_EQ(sink.frames(), 10);
  EXPECT_TRUE(fs::exists(dir / "frames" / "frame_0009.png"));
  ASSERT_FALSE(sink.video().empty()) << "no video codec (mp4v or MJPG) could be opened";
  EXPECT_GT(fs::file_size(sink.video()), 1000u);
  std::printf("video codec: %s -> %s\n", sink.codec().c_str(), sink.video().string().c_str());
}
