#include "chart_command.h"

#include <memory>
#include <optional>
#include <string>

#include "chart_options.h"
#include "exit_status.h"
#include "iglic/figure/chart_figure.h"
#include "iglic/render/chart_renderer.h"
#include "image_output.h"
#include "messages.h"
#include "output_target.h"

namespace iglic::cli {
namespace {

struct ChartCommandOptions {
  ImageOutputOptions image{};
  ChartContentOptions content{};
  std::optional<std::string> ratio{};  ///< One curve only.
};

int run_chart(const ChartCommandOptions& options) {
  const ChartContentOptions& content = options.content;
  if (options.ratio && content.ratios) {
    print_error("give either --ratio or --ratios, not both");
    return kUsageError;
  }
  figure::ChartOptions chart_options;
  if (options.ratio) {
    const std::optional<double> ratio = parse_ratio(*options.ratio, "--ratio");
    if (!ratio) return kBadInputData;
    chart_options.ratios = {*ratio};
  } else if (content.ratios) {
    const auto ratios = parse_ratio_list(*content.ratios, "--ratios");
    if (!ratios) return kBadInputData;
    chart_options.ratios = *ratios;
  }
  if (content.shade) {
    if (chart_options.ratios.size() != 1) {
      print_error("--shade shades region B4 for one ratio: give --ratio R (or --ratios "
                  "with one value)");
      return kUsageError;
    }
    chart_options.shaded_ratio = chart_options.ratios.front();
  }
  chart_options.degrees = content.degrees;
  if (content.title) {
    chart_options.title = *content.title;
  } else {
    chart_options.title = "Initial Grasp Liftability Chart";
    if (chart_options.shaded_ratio) {
      chart_options.title += " for " + figure::curve_label(*chart_options.shaded_ratio);
    }
  }

  const std::optional<ImageDestination> destination = image_destination(options.image, "chart");
  if (!destination) return kUsageError;
  OutputTarget target(destination->path);
  if (target.open_failed()) return kFileError;
  const figure::Chart chart = figure::ChartBuilder().finish(chart_options);
  return write_chart(chart, options.image, *destination, target);
}

}  // namespace

Subcommand add_chart_command(CLI::App& app) {
  const auto options = std::make_shared<ChartCommandOptions>();
  CLI::App& command = *app.add_subcommand(
      "chart", "Draw the Initial Grasp Liftability Chart: the curves C (eq. 15) below which contact "
               "4 can break");
  command.add_option("--ratio", options->ratio, "Draw the one curve C for this ratio t2/t3")
      ->type_name("R");
  add_image_output_options(command, options->image, render::kSmallestChartWidth,
                           render::kSmallestChartHeight);
  add_chart_content_options(command, options->content);
  command.add_flag("--shade", options->content.shade,
                   "With one ratio: shade region B4 below its curve and say whether B3 holds");
  command.footer(
      "Examples:\n"
      "  iglic chart -o chart.png\n"
      "  iglic chart --ratio -0.6 --shade -o fig3.svg     # the paper's Fig. 3\n"
      "  iglic chart --ratios -2,-1,-0.6,0,0.6,1,2 --degrees -o family.pdf\n"
      "\n"
      "Without -o the chart goes to chart.png (or chart.svg, chart.pdf with --format).\n"
      + std::string(kExitStatusHelp));
  return {&command, [options] { return run_chart(*options); }, {"--ratio", "--ratios"}};
}

}  // namespace iglic::cli
