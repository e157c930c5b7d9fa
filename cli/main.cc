// iglic: the Initial Grasp Liftability Chart of Trinkle and Paul (1989) on the command line.

#include <csignal>
#include <exception>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "analyze_command.h"
#include "plan_command.h"
#include "angle_arguments.h"
#include "chart_command.h"
#include "classify_command.h"
#include "draw_command.h"
#include "exit_status.h"
#include "iglic/io/atomic_file.h"
#include "parse_errors.h"
#include "plot_command.h"
#include "progress.h"
#include "robust_command.h"
#include "subcommand.h"

int main(int argc, char** argv) {
  // A closed output pipe is reported by write(2) as EPIPE and handled where we write.
  std::signal(SIGPIPE, SIG_IGN);
  // Likewise a file-size limit: write(2) fails with EFBIG, reported as exit status 3, and
  // the temporary output file is removed, instead of the process being killed.
  std::signal(SIGXFSZ, SIG_IGN);
  iglic::io::remove_temporary_files_on_signals();
  iglic::cli::clear_progress_line_on_signals();

  try {
    CLI::App app{
        "iglic: will a frictionless object squeezed on a support lift, jam or slide, and which "
        "support contact breaks first? (Trinkle and Paul's Initial Grasp Liftability Chart)",
        "iglic"};
    app.set_version_flag("--version", "iglic " IGLIC_VERSION);
    app.require_subcommand(1);
    app.failure_message(iglic::cli::describe_parse_error);
    app.footer(
        "Examples:\n"
        "  iglic classify --psi1 pi --psi2 -pi/4 --ratio -0.75 --tg-ratio -0.5\n"
        "  iglic classify --input samples/paper-grasps.csv\n"
        "  iglic analyze samples/objects.json --format text\n"
        "\n"
        + std::string(iglic::cli::kExitStatusHelp));

    // The subcommands, in the order --help lists them: adding one is one line here.
    const std::vector<iglic::cli::Subcommand> subcommands{
        iglic::cli::add_classify_command(app),
        iglic::cli::add_plot_command(app),
        iglic::cli::add_analyze_command(app),
        iglic::cli::add_robust_command(app),
        iglic::cli::add_plan_command(app),
        iglic::cli::add_chart_command(app),
        iglic::cli::add_draw_command(app),
    };

    std::vector<std::string_view> negative_value_options;
    for (const iglic::cli::Subcommand& subcommand : subcommands) {
      iglic::cli::collect_unexpected_arguments(*subcommand.command);
      negative_value_options.insert(negative_value_options.end(),
                                    subcommand.negative_value_options.begin(),
                                    subcommand.negative_value_options.end());
    }
    std::vector<std::string> arguments =
        iglic::cli::join_negative_values(argc, argv, negative_value_options);
    // CLI11 takes the arguments in reverse order, without the program name.
    std::vector<std::string> reversed(arguments.rbegin(), arguments.rend() - 1);
    try {
      app.parse(reversed);
      iglic::cli::refuse_unexpected_arguments(app);
    } catch (const CLI::ParseError& error) {
      const int code = app.exit(error);
      return code == 0 ? iglic::cli::kSuccess : iglic::cli::kUsageError;
    }
    for (const iglic::cli::Subcommand& subcommand : subcommands) {
      if (subcommand.command->parsed()) return subcommand.run();
    }
    return iglic::cli::kUsageError;
  } catch (const std::bad_alloc&) {
    std::cerr << "iglic: out of memory\n";
    return iglic::cli::kInternalError;
  } catch (const std::exception& error) {
    std::cerr << "iglic: internal error: " << error.what() << " (please report this)\n";
    return iglic::cli::kInternalError;
  }
}
