// iglic.chart and iglic.plot: the chart built by the figure layer, drawn by the renderer
// and written through an AtomicFile, as `iglic chart` and `iglic plot` do, so the same
// chart gives the CLI's bytes. The page and format are checked first, with the CLI's
// limits and its sentences, naming the keyword arguments where the CLI names options.

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include <pybind11/stl.h>

#include "bindings.h"
#include "grasp_arrays.h"
#include "iglic/core/number_format.h"
#include "iglic/figure/chart_figure.h"
#include "iglic/io/atomic_file.h"
#include "iglic/io/text_quote.h"
#include "iglic/render/chart_renderer.h"
#include "iglic/render/surface.h"

namespace iglic::python {
namespace {

namespace py = pybind11;

// scale's range, as the CLI's --scale: the renderer takes (0, 8]; below a quarter nothing
// is legible.
constexpr double kSmallestScale = 0.25;
constexpr double kLargestScale = 8;

std::string range_text(double smallest, double largest) {
  return rounded_number(smallest, 7) + " to " + rounded_number(largest, 7);
}

void check_range(std::string_view name, double value, double smallest, double largest) {
  if (!(value >= smallest && value <= largest)) {
    throw py::value_error(std::string(name) + ": " + rounded_number(value, 7) +
                          " must be from " + range_text(smallest, largest));
  }
}

void warn(const std::string& text) {
  if (PyErr_WarnEx(PyExc_UserWarning, text.c_str(), 2) != 0) throw py::error_already_set();
}

// The PDF date as the CLI takes it: SOURCE_DATE_EPOCH when it holds a number of seconds,
// else the fixed date.
std::int64_t document_time() {
  const char* text = std::getenv("SOURCE_DATE_EPOCH");
  if (text == nullptr || *text == '\0') return render::kFixedDocumentTime;
  if (const auto seconds = render::document_time_from_epoch(text)) return *seconds;
  warn("SOURCE_DATE_EPOCH is not a number of seconds: ignored");
  return render::kFixedDocumentTime;
}

// The page and the file, checked before any work, as the CLI checks its options.
struct Destination {
  std::string path{};
  render::ImageFormat format{render::ImageFormat::png};
  render::PageOptions page{};
};

Destination destination(const std::string& path, const std::optional<std::string>& format,
                        double width, double height, const std::optional<double>& scale) {
  Destination made;
  made.path = path;
  // The path as messages show it: a Python str is UTF-8, and a file's name need not be.
  const std::string shown_path = io::escape_for_message(path);
  check_range("width", width, render::kSmallestChartWidth, render::kLargestPage);
  check_range("height", height, render::kSmallestChartHeight, render::kLargestPage);
  if (scale) check_range("scale", *scale, kSmallestScale, kLargestScale);
  const std::optional<render::ImageFormat> named_by_path = render::image_format_from_path(path);
  if (format) {
    const std::optional<render::ImageFormat> named = render::image_format_from_name(*format);
    if (!named) {
      throw py::value_error("format: " + io::quote_for_message(*format) +
                            " is not one of png, svg or pdf");
    }
    if (named_by_path && *named_by_path != *named) {
      // PDF bytes in x.svg would make a file that no viewer opens as its name says.
      throw py::value_error(shown_path + " names " + std::string(render::image_format_name(*named_by_path)) +
                            " output, but format is " + *format +
                            ": drop format= or change the file's extension");
    }
    made.format = *named;
  } else if (named_by_path) {
    made.format = *named_by_path;
  } else {
    throw py::value_error("cannot tell the image format of " + shown_path +
                          " from its extension (.png, .svg, .pdf): give format=");
  }
  made.page.width = width;
  made.page.height = height;
  made.page.scale = scale.value_or(1.0);
  if (made.format == render::ImageFormat::png) {
    // Cairo's image surfaces stop at kLargestPngSide pixels a side, and the chart is not
    // legible below its smallest page.
    const int pixels_across = render::device_pixels(width, made.page.scale);
    const int pixels_up = render::device_pixels(height, made.page.scale);
    const std::string makes = "scale " + rounded_number(made.page.scale, 7) + " makes a " +
                              std::to_string(pixels_across) + " x " + std::to_string(pixels_up) +
                              " pixel PNG; ";
    if (pixels_across > render::kLargestPngSide || pixels_up > render::kLargestPngSide) {
      throw py::value_error(makes + "the largest is " + std::to_string(render::kLargestPngSide) +
                            " pixels a side");
    }
    if (pixels_across < render::kSmallestChartWidth || pixels_up < render::kSmallestChartHeight) {
      throw py::value_error(makes + "the smallest legible is " +
                            rounded_number(render::kSmallestChartWidth, 7) + " x " +
                            rounded_number(render::kSmallestChartHeight, 7) + " pixels");
    }
  } else if (scale) {
    warn("scale applies to PNG only; ignored for " +
         std::string(render::image_format_name(made.format)) + " output");
  }
  made.page.document_time = document_time();
  return made;
}

// The curve family: None for the default, else one ratio or any sequence of them.
std::optional<std::vector<double>> ratio_list(const py::object& ratios) {
  if (ratios.is_none()) return std::nullopt;
  const py::module_ numpy = py::module_::import("numpy");
  const auto values = py::array_t<double, py::array::c_style | py::array::forcecast>(
      numpy.attr("ravel")(numpy.attr("asarray")(ratios, "float64")));
  std::vector<double> list(values.data(), values.data() + values.size());
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (!std::isfinite(list[i])) {
      std::string text = "ratios[" + std::to_string(i) + "]: ";
      append_number(text, list[i]);
      throw py::value_error(text + " must be a finite number");
    }
  }
  return list;
}

void raise_os_error(const std::string& text) {
  PyErr_SetObject(PyExc_OSError, py::str(io::escape_for_message(text)).ptr());
  throw py::error_already_set();
}

// Draws `chart` and writes it to the destination, replacing the file only once it is
// complete.
void write_chart(const figure::Chart& chart, const Destination& to) {
  render::RenderResult rendered;
  {
    const py::gil_scoped_release release;
    rendered = render::render_chart(chart, to.page, to.format);
  }
  if (!rendered.error.empty()) throw std::runtime_error("cannot draw the chart: " + rendered.error);
  io::AtomicFile file(to.path);
  if (!file.ok()) raise_os_error(file.error());
  const std::string& bytes = rendered.bytes;
  for (std::size_t written = 0; written < bytes.size();) {
    const ssize_t count = ::write(file.fd(), bytes.data() + written, bytes.size() - written);
    if (count < 0 && errno == EINTR) continue;
    if (count < 0) raise_os_error("cannot write " + to.path + ": " + std::strerror(errno));
    written += static_cast<std::size_t>(count);
  }
  if (!file.commit()) raise_os_error(file.error());
}

void draw_chart(const std::string& path, const py::object& ratios, bool shade,
                const std::optional<std::string>& title, bool degrees, double width, double height,
                const std::optional<double>& scale, const std::optional<std::string>& format) {
  const Destination to = destination(path, format, width, height, scale);
  figure::ChartOptions options;
  if (auto list = ratio_list(ratios)) options.ratios = std::move(*list);
  if (shade) {
    if (options.ratios.size() != 1) {
      throw py::value_error("shade shades region B4 for one ratio: give ratios=R (or a list "
                            "of one value)");
    }
    options.shaded_ratio = options.ratios.front();
  }
  options.degrees = degrees;
  if (title) {
    options.title = *title;
  } else {
    options.title = "Initial Grasp Liftability Chart";
    if (options.shaded_ratio) options.title += " for " + figure::curve_label(*options.shaded_ratio);
  }
  write_chart(figure::ChartBuilder().finish(options), to);
}

void draw_plot(const std::string& path, const py::object& psi1, const py::object& psi2,
               const py::object& ratio, const py::object& tg_ratio, const std::optional<std::vector<std::string>>& names,
               const py::object& ratios, bool shade, const std::optional<std::string>& title,
               bool degrees, double width, double height, const std::optional<double>& scale,
               const std::optional<std::string>& format) {
  const Destination to = destination(path, format, width, height, scale);
  const GraspArrays grasps(psi1, psi2, ratio, tg_ratio);
  if (names && names->size() != grasps.size()) {
    throw py::value_error("names: " + std::to_string(names->size()) + " names for " +
                          std::to_string(grasps.size()) + " grasps");
  }
  if (const auto refused = grasps.first_refused(0, grasps.size())) {
    throw py::value_error(grasps.describe_refusal(*refused));
  }
  // The crowd's grid as fine as the CLI's for the same page, so that both draw alike.
  figure::ChartBuilder builder(render::crowd_grid_cells(to.page, to.format));
  // A grasp without a name is "grasp N", N from 1 in C order, as the CLI numbers records.
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    const std::string name = names ? (*names)[i] : std::string();
    builder.add_grasp(name.empty() ? "grasp " + std::to_string(i + 1) : name, grasps.grasp(i));
  }
  figure::ChartOptions options;
  if (auto list = ratio_list(ratios)) options.ratios = std::move(*list);
  options.degrees = degrees;
  if (shade) {
    const std::size_t distinct = builder.grasp_ratios().size();
    if (distinct != 1) {
      throw py::value_error(
          "shade shades region B4 for one ratio, but the grasps on the chart have " +
          (distinct > figure::kMaxGraspCurves ? "more than " + std::to_string(figure::kMaxGraspCurves)
                                              : std::to_string(distinct)) +
          " distinct ratios");
    }
    options.shaded_ratio = builder.grasp_ratios().front();
  }
  if (title) options.title = *title;
  figure::Chart chart = std::move(builder).finish(options);
  if (!title) {
    chart.title = "Initial Grasp Liftability Chart: " + std::to_string(chart.grasp_count) +
                  (chart.grasp_count == 1 ? " grasp" : " grasps");
  }
  write_chart(chart, to);
}

}  // namespace

void add_chart(py::module_& module) {
  module.attr("DEFAULT_RATIOS") =
      py::tuple(py::cast(std::vector<double>(figure::kDefaultRatios.begin(),
                                             figure::kDefaultRatios.end())));
  module.def("_chart", &draw_chart, py::arg("path"), py::arg("ratios"), py::arg("shade"),
             py::arg("title"), py::arg("degrees"), py::arg("width"), py::arg("height"),
             py::arg("scale"), py::arg("format"), "iglic.chart's native half.");
  module.def("_plot", &draw_plot, py::arg("path"), py::arg("psi1"), py::arg("psi2"),
             py::arg("ratio"), py::arg("tg_ratio"), py::arg("names"), py::arg("ratios"),
             py::arg("shade"), py::arg("title"), py::arg("degrees"), py::arg("width"),
             py::arg("height"), py::arg("scale"), py::arg("format"), "iglic.plot's native half.");
}

}  // namespace iglic::python
