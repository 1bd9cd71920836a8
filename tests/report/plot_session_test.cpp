// The PLplot door: atomic writes, unwritable paths, repeated and concurrent figures,
// silence on success, and PLplot's own error paths (plabort, plexit) turned into
// exceptions instead of messages or a process exit.
#include "report/plot_session.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <stdexcept>
#include <thread>

#include <plplot/plstream.h>

#include "figure_files.hpp"
#include "isense/report/bar_chart.hpp"
#include "isense/report/line_plot.hpp"
#include "isense/report/scatter_plot.hpp"

// Internal PLplot entry points (plplotP.h), exported by libplplot.
extern "C" void plexit(const char* message);
extern "C" void plabort(const char* message);

namespace isense::report {
namespace {

namespace fs = std::filesystem;
using testing::expect_figure;
using testing::ScratchDir;

LinePlot small_plot(const std::string& title) {
  LinePlot plot;
  plot.title = title;
  plot.width_px = 320;
  plot.height_px = 240;
  LineSeries s;
  s.name = "ramp";
  s.x = {0.0, 1.0, 2.0, 3.0};
  s.y = {0.0, 1.0, 4.0, 9.0};
  s.marker = Marker::kPlus;
  plot.series = {s};
  return plot;
}

// Runs f and returns its runtime_error message ("" if none was thrown).
template <typename F>
std::string runtime_error_of(F&& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(PlotSession, FormatFollowsExtensionCaseInsensitively) {
  EXPECT_EQ(detail::format_for("a/b.svg"), detail::Format::kSvg);
  EXPECT_EQ(detail::format_for("a/b.PNG"), detail::Format::kPng);
  EXPECT_THROW(detail::format_for("a/b.jpg"), std::invalid_argument);
  EXPECT_THROW(detail::format_for("a/b"), std::invalid_argument);
}

TEST(PlotSession, UnwritablePathThrowsNamingItAndLeavesNoTemporary) {
  ScratchDir dir;
  std::ofstream(dir / "plain_file") << "x";  // a file where a directory is needed
  for (const std::string ext : {"png", "svg"}) {
    const fs::path path = dir / "plain_file" / ("figure." + ext);
    const std::string message = runtime_error_of([&] { write_line_plot(path, small_plot("t")); });
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  }
  EXPECT_TRUE(dir.temporaries().empty());
}

TEST(PlotSession, FailedRenameLeavesNoTemporary) {
  ScratchDir dir;
  const fs::path path = dir / "taken.png";
  fs::create_directory(path);  // rename(temporary, directory) fails
  fs::create_directory(path / "inside");
  const std::string message = runtime_error_of([&] { write_line_plot(path, small_plot("t")); });
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_TRUE(dir.temporaries().empty());
  EXPECT_TRUE(fs::is_directory(path / "inside"));
}

TEST(PlotSession, CreatesMissingDirectoriesAndReplacesExistingFiles) {
  ScratchDir dir;
  const fs::path path = dir / "a" / "b" / "figure.png";
  write_line_plot(path, small_plot("first"));
  expect_figure(path, 320, 240, "first");
  LinePlot bigger = small_plot("second");
  bigger.width_px = 400;
  write_line_plot(path, bigger);
  expect_figure(path, 400, 240, "second");
  EXPECT_TRUE(dir.temporaries().empty());
}

// The file's bytes, with cairo's process-wide surface counter ("surface167") masked.
std::string normalized(const fs::path& path) {
  return std::regex_replace(testing::read_bytes(path), std::regex("surface[0-9]+"), "surface");
}

TEST(PlotSession, RepeatedFiguresAreIdentical) {
  // Same input, same bytes: nothing of one figure's PLplot state leaks into the next.
  ScratchDir dir;
  for (const std::string ext : {"png", "svg"}) {
    const fs::path first = dir / ("first." + ext), second = dir / ("second." + ext);
    write_line_plot(first, small_plot("again"));
    BarChart other;
    other.categories = {"a", "b"};
    other.series = {testing::bar_series("s", {1.0, 2.0}, {0.1, 0.2})};
    write_bar_chart(dir / ("between." + ext), other);
    write_line_plot(second, small_plot("again"));
    EXPECT_TRUE(normalized(first) == normalized(second)) << ext << " files differ";
  }
}

TEST(PlotSession, SuccessIsSilent) {
  ScratchDir dir;
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  write_line_plot(dir / "quiet.png", small_plot("quiet"));
  write_line_plot(dir / "quiet.svg", small_plot("quiet"));
  const std::string out = ::testing::internal::GetCapturedStdout();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(out, "");
  EXPECT_EQ(err, "");
}

TEST(PlotSession, ConcurrentFiguresAllComeOutWhole) {
  ScratchDir dir;
  constexpr int kPerThread = 6;
  auto work = [&dir](int thread) {
    for (int i = 0; i < kPerThread; ++i) {
      const std::string name = "t" + std::to_string(thread) + "_" + std::to_string(i);
      if (i % 2 == 0) {
        write_line_plot(dir / (name + ".png"), small_plot(name));
      } else {
        ScatterPlot plot;
        plot.title = name;
        plot.point_sets = {testing::points_layer("p", core::PointSet::Random(50, 2))};
        write_scatter_plot(dir / (name + ".svg"), plot);
      }
    }
  };
  std::thread a(work, 0), b(work, 1);
  a.join();
  b.join();
  for (int thread = 0; thread < 2; ++thread) {
    for (int i = 0; i < kPerThread; ++i) {
      const std::string name = "t" + std::to_string(thread) + "_" + std::to_string(i);
      if (i % 2 == 0) {
        expect_figure(dir / (name + ".png"), 320, 240, name);
      } else {
        expect_figure(dir / (name + ".svg"), 800, 600, name);
      }
    }
  }
  EXPECT_TRUE(dir.temporaries().empty());
}

TEST(PlotSession, PlplotExitBecomesAnExceptionAndTheNextFigureWorks) {
  ScratchDir dir;
  const fs::path path = dir / "fatal.png";
  Figure figure;
  ::testing::internal::CaptureStderr();
  const std::string message = runtime_error_of([&] {
    detail::render_to_file(path, figure, [](plstream&) { plexit("simulated fatal error"); });
  });
  ::testing::internal::GetCapturedStderr();
  EXPECT_NE(message.find("simulated fatal error"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(dir.temporaries().empty());
  write_line_plot(dir / "after.png", small_plot("after"));
  expect_figure(dir / "after.png", 320, 240, "after");
}

TEST(PlotSession, PlplotAbortBecomesAQuietException) {
  ScratchDir dir;
  const fs::path path = dir / "abort.svg";
  Figure figure;
  ::testing::internal::CaptureStderr();
  const std::string message = runtime_error_of([&] {
    detail::render_to_file(path, figure, [](plstream& pls) {
      pls.adv(0);
      plabort("simulated abort");
    });
  });
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(message.find("simulated abort"), std::string::npos) << message;
  EXPECT_EQ(err, "");
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(dir.temporaries().empty());
}

TEST(PlotSession, ExceptionsFromDrawingPropagateAndRemoveTheTemporary) {
  ScratchDir dir;
  Figure figure;
  EXPECT_THROW(detail::render_to_file(dir / "x.png", figure,
                                      [](plstream&) { throw std::logic_error("drawing bug"); }),
               std::logic_error);
  EXPECT_TRUE(dir.temporaries().empty());
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}

}  // namespace
}  // namespace isense::report
