// The renderer: OSMesa draws what it is told, the cascade scene fills blades and shades the
// field, plots and videos land on disk.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <tdflutter/render/cascade_scene.hpp>
#include <tdflutter/render/frame_sink.hpp>
#include <tdflutter/render/plot.hpp>
#include <tdflutter/render/study_pictures.hpp>

#include <opencv2/videoio.hpp>

using namespace tdflutter;
namespace fs = std::filesystem;

TEST(Render, OffscreenContextDrawsAndShowsItsPixelsTopRowFirst) {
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
  const cv::Mat image = gl.pixels();
  ASSERT_EQ(image.rows, 32);
  ASSERT_EQ(image.cols, 64);
  EXPECT_EQ(image.at<cv::Vec4b>(4, 30), cv::Vec4b(255, 0, 0, 255)) << "RGBA red at the top";
  EXPECT_EQ(image.at<cv::Vec4b>(28, 30), cv::Vec4b(255, 255, 255, 255)) << "white at the bottom";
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

namespace {

// A synthetic passage: a C-like grid around a thick lens-shaped "blade" along j = 0, value = x;
// `lift` moves the blade and the inner grid lines up.
render::passage_snapshot lens(double lift = 0.0) {
  render::passage_snapshot p;
  const int ni = 41, nj = 9;
  p.x.resize(ni, nj);
  p.y.resize(ni, nj);
  p.value.resize(ni, nj);
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      // i runs from the trailing edge along the lower side to the leading edge (x = 0) and back
      // along the upper side, as on a C-grid; j from the blade outwards.
      const double s = static_cast<double>(i) / (ni - 1), t = j / (nj - 1.0), x = std::abs(2.0 * s - 1.0);
      p.x(i, j) = x;
      p.y(i, j) = (s < 0.5 ? -1.0 : 1.0) * (0.06 + 0.3 * t) * std::sqrt(std::max(0.0, x * (1.0 - x)) + 0.01 * t) +
                  (1.0 - t) * lift;
      p.value(i, j) = p.x(i, j);
    }
  p.trailing_edge_lower = 0;
  p.trailing_edge_upper = ni - 1;
  return p;
}

}  // namespace

TEST(Render, BladePixelsHaveTheBladeColourAndMovingBladesChangeOnlyNearThem) {
  render::scene_settings s;
  s.width = 400;
  s.height = 240;
  s.blades_shown = 1;
  s.range = {-0.5, 1.5};
  render::cascade_renderer r(s);
  render::cascade_frame still, moved;
  still.passages = {lens(0.0)};
  moved.passages = {lens(0.03)};
  const cv::Mat a = r.render(still), b = r.render(moved);
  ASSERT_EQ(a.size(), cv::Size(400, 240));
  // The blade's centre (x = 0.5, y = 0) in pixels: find the darkest grey pixels' centroid.
  cv::Mat grey_blade;
  cv::inRange(a, cv::Scalar(55, 55, 55), cv::Scalar(80, 80, 80), grey_blade);  // (0.25, 0.25, 0.27) × 255
  const auto m = cv::moments(grey_blade, true);
  ASSERT_GT(m.m00, 200.0) << "blade pixels present";
  const cv::Point centre(static_cast<int>(m.m10 / m.m00), static_cast<int>(m.m01 / m.m00));
  const auto c = a.at<cv::Vec3b>(centre);
  EXPECT_NEAR(c[0], 0.27 * 255, 3);
  EXPECT_NEAR(c[1], 0.25 * 255, 3);
  EXPECT_NEAR(c[2], 0.25 * 255, 3);
  // Frames differ where the blade moved and match far from it (the outer grid lines stay).
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
  EXPECT_GT(cv::countNonZero(diff(cv::Rect(centre.x - 20, centre.y - 20, 40, 40)) > 30), 20) << "changed at the blade";
  // Away from the blade (the background above the grid, and the field near its outer lines,
  // which stay) nothing changes beyond the shading's interpolation on moved triangles.
  EXPECT_EQ(cv::countNonZero(diff(cv::Rect(0, 0, 340, 12))), 0) << "background unchanged";
  EXPECT_EQ(cv::countNonZero(diff(cv::Rect(centre.x - 20, 20, 40, 15)) > 30), 0) << "field near the outer lines unchanged";
}

TEST(Render, CascadeFrameFillsBladesShadesTheFieldAndIsAntiAliased) {
  const render::passage_snapshot p = lens();
  render::cascade_frame f;
  f.tau = 1.25;
  f.passages = {p};
  render::scene_settings s;
  s.width = 320;
  s.height = 180;
  s.blades_shown = 2;
  s.gap = 0.4;
  s.range = {0.0, 1.0};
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
  // The series colour spans the plotted range: a sine over [0, 10) fills most of the height.
  const cv::Mat image = p.draw(1000, 620);
  cv::Mat mask;
  const auto colour = render::series_colour(0);
  cv::inRange(image, colour - cv::Scalar(40, 40, 40), colour + cv::Scalar(40, 40, 40), mask);
  const cv::Rect box = cv::boundingRect(mask);
  EXPECT_GT(box.height, 0.75 * (620 - 50 - 70)) << "y from -1 to 1 of a range padded by 5 %";
  EXPECT_GT(box.width, 0.9 * (1000 - 95 - 25)) << "x over the whole axis";
  render::frame_sink sink(dir / "frames", "movie", 10.0);
  for (int n = 0; n < 10; ++n) sink.write(cv::Mat(72, 128, CV_8UC3, cv::Scalar(25 * n, 0, 255 - 25 * n)));
  sink.close();
  EXPECT_EQ(sink.frames(), 10);
  EXPECT_TRUE(fs::exists(dir / "frames" / "frame_0009.png"));
  ASSERT_FALSE(sink.video().empty()) << "no video codec (mp4v or MJPG) could be opened";
  EXPECT_GT(fs::file_size(sink.video()), 1000u);
  std::printf("video codec: %s -> %s\n", sink.codec().c_str(), sink.video().string().c_str());
  cv::VideoCapture video(sink.video().string());
  ASSERT_TRUE(video.isOpened());
  int frames = 0;
  for (cv::Mat f; video.read(f);) ++frames;
  EXPECT_EQ(frames, 10);
}

TEST(Render, BothCodecsOfTheFallbackWorkOnThisSystem) {
  // Stock Debian 12 (OpenCV 4.6, FFmpeg backend): MP4/mp4v and AVI/MJPG both write and read back.
  const fs::path dir = fs::temp_directory_path() / "tdflutter_codec_test";
  fs::create_directories(dir);
  for (const auto& [name, fourcc] : {std::pair{"a.mp4", "mp4v"}, std::pair{"a.avi", "MJPG"}}) {
    cv::VideoWriter w((dir / name).string(), cv::VideoWriter::fourcc(fourcc[0], fourcc[1], fourcc[2], fourcc[3]), 10.0,
                      cv::Size(64, 48));
    ASSERT_TRUE(w.isOpened()) << fourcc;
    for (int n = 0; n < 5; ++n) w.write(cv::Mat(48, 64, CV_8UC3, cv::Scalar(40 * n, 80, 120)));
    w.release();
    cv::VideoCapture r((dir / name).string());
    int frames = 0;
    for (cv::Mat f; r.read(f);) ++frames;
    EXPECT_EQ(frames, 5) << fourcc;
  }
}

// The animation's frames are rendered on several threads, each with its own OSMesa context: every
// PNG must be the frame one renderer draws for that frame, and the video must hold the frames in
// their order (each video frame nearest its own PNG).
TEST(Render, FramesRenderedOnSeveralThreadsAreTheOneThreadFramesInOrder) {
  const fs::path dir = fs::temp_directory_path() / "tdflutter_render_frames_test";
  fs::remove_all(dir);
  std::vector<render::cascade_frame> frames(9);
  for (std::size_t k = 0; k < frames.size(); ++k) frames[k].passages = {lens(0.01 * static_cast<double>(k))};
  study::picture_settings p;
  p.width = 320;
  p.height = 180;
  p.blades_shown = 1;
  const auto written = render::detail::render_frames(dir, "movie", 10.0, frames, p, 0.4, "cp", "test");
  ASSERT_EQ(written.frames, 9);
  const auto [lo, hi] = render::robust_range(frames);
  auto ss = render::scene_settings_for(p, 0.4, "cp", lo, hi);
  ss.title = "test";
  render::cascade_renderer one(ss);
  std::vector<cv::Mat> png;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04zu.png", k);
    png.push_back(cv::imread((dir / name).string()));
    ASSERT_FALSE(png.back().empty()) << name;
    cv::Mat diff;
    cv::absdiff(png.back(), one.render(frames[k]), diff);
    EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0) << "frame " << k << " differs from the one-thread rendering";
  }
  ASSERT_FALSE(written.video.empty());
  cv::VideoCapture video(written.video.string());
  ASSERT_TRUE(video.isOpened());
  int k = 0;
  for (cv::Mat f; video.read(f); ++k) {
    ASSERT_LT(k, 9);
    double best = 1e300;
    int nearest = -1;
    for (int m = 0; m < 9; ++m) {
      const double d = cv::norm(f, png[static_cast<std::size_t>(m)], cv::NORM_L1);
      if (d < best) best = d, nearest = m;
    }
    EXPECT_EQ(nearest, k) << "video frame " << k;
  }
  EXPECT_EQ(k, 9);
}

// The colour range is the 1st and 99th percentile of every value of every frame, whatever their order.
TEST(Render, RobustRangeIsTheFirstAndNinetyNinthPercentile) {
  std::vector<double> values(1000);
  for (std::size_t k = 0; k < values.size(); ++k) values[k] = static_cast<double>((k * 617) % 1000);  // 0..999 shuffled
  std::vector<render::cascade_frame> frames(2);
  for (std::size_t f = 0; f < 2; ++f) {
    render::passage_snapshot q;
    q.value = Eigen::Map<const Eigen::ArrayXXd>(values.data() + 500 * f, 25, 20);
    frames[f].passages = {q};
  }
  const auto [lo, hi] = render::robust_range(frames);
  EXPECT_EQ(lo, 10.0);
  EXPECT_EQ(hi, 989.0);
}
