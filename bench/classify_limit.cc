// The floor under `iglic classify --input - --format csv`: the least a program can do to
// write the same bytes for the same rows. It reads plain CSV rows psi1,psi2,ratio,tg_ratio
// (numbers only, as scripts/random-grasps.sh writes them: no names, quotes, angle syntax
// or errors), classifies them with the core's closed forms, finds their margins, and
// writes classify's CSV, in chunks of the input on N threads. Nothing is checked, nothing is said about bad input:
// it is a yardstick for iglic's own reading, checking and writing, not a tool.
//
// Usage: iglic_classify_limit [--threads N] [--to-chars] [FILE] > results.csv
//   FILE        the input (default: standard input)
//   --to-chars  shortest digits by std::to_chars rather than iglic's append_number
//               (Dragonbox where the build has fmt), to show what each costs.

#include <fcntl.h>
#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "iglic/core/chart_margins.h"
#include "iglic/core/liftability.h"
#include "iglic/core/number_format.h"

namespace {

bool use_to_chars = false;

void append(std::string& out, double value) {
  if (!use_to_chars) {
    iglic::append_number(out, value);
    return;
  }
  char digits[32];
  out.append(digits, std::to_chars(digits, digits + sizeof digits, value).ptr);
}

void append(std::string& out, const std::optional<double>& value) {
  if (value) append(out, *value);
}

// The rows of `text` (whole lines), classified, as classify's CSV rows.
void classify_rows(std::string_view text, std::string& out) {
  out.clear();
  const char* at = text.data();
  const char* const end = text.data() + text.size();
  while (at < end) {
    double fields[4] = {};
    for (double& field : fields) {
      at = std::from_chars(at, end, field).ptr + 1;  // past the comma or the line's end
    }
    iglic::GraspConfiguration grasp{fields[0], fields[1], fields[2], fields[3]};
    const iglic::LiftabilityResult result = iglic::classify(grasp);
    out += ',';
    append(out, result.psi1);
    out += ',';
    append(out, result.psi2);
    out += ',';
    append(out, grasp.ratio);
    out += ',';
    append(out, *grasp.tg_ratio);
    out += ',';
    out.append(iglic::outcome_name(result.outcome));
    out += ',';
    append(out, result.n21);
    out += ',';
    append(out, result.n23);
    out += ',';
    append(out, result.n24);
    out += ',';
    append(out, result.c2_star);
    out += ',';
    append(out, result.c1_star);
    out += ',';
    if (const auto margin = iglic::angle_margin(grasp, result)) append(out, margin->radius);
    out += ',';
    if (const auto margin = iglic::ratio_margin(grasp, result)) append(out, margin->change);
    out += '\n';
  }
}

void write_all(const std::string& text) {
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(STDOUT_FILENO, text.data() + written, text.size() - written);
    if (n <= 0) std::exit(3);
    written += static_cast<std::size_t>(n);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t threads = 1;
  int input = STDIN_FILENO;
  for (int i = 1; i < argc; ++i) {
    const std::string_view argument = argv[i];
    if (argument == "--to-chars") {
      use_to_chars = true;
    } else if (argument == "--threads" && i + 1 < argc) {
      threads = std::strtoul(argv[++i], nullptr, 10);
      if (threads == 0) threads = 1;
    } else if (input == STDIN_FILENO && !argument.starts_with("-")) {
      input = ::open(argv[i], O_RDONLY);
      if (input < 0) {
        std::perror(argv[i]);
        return 3;
      }
    } else {
      std::fputs("usage: iglic_classify_limit [--threads N] [--to-chars] [FILE] > out.csv\n",
                 stderr);
      return 1;
    }
  }
  constexpr std::size_t kChunk = 1 << 20;
  std::string pending;  // input read and not yet cut into chunks
  // Each thread's output on a cache line of its own: two strings side by side would share
  // one, and every append to either would take it from the other thread.
  struct alignas(64) Output {
    std::string text;
  };
  std::vector<std::string> chunks(threads);
  std::vector<Output> outputs(threads);
  bool header_done = false;
  bool at_end = false;
  while (!at_end) {
    // Up to `threads` chunks of whole lines, then each classified on a thread of its own.
    std::size_t filled = 0;
    while (filled < threads && !at_end) {
      std::string& chunk = chunks[filled];
      chunk.resize(kChunk);
      const ssize_t n = ::read(input, chunk.data(), kChunk);
      if (n <= 0) {
        at_end = true;
        chunk = std::move(pending);
        pending.clear();
      } else {
        chunk.resize(static_cast<std::size_t>(n));
        chunk.insert(0, pending);
        const std::size_t last_line_end = chunk.rfind('\n');
        pending.assign(chunk, last_line_end + 1);
        chunk.resize(last_line_end + 1);
      }
      if (!header_done && !chunk.empty()) {
        chunk.erase(0, chunk.find('\n') + 1);  // the input's header
        write_all(
            "name,psi1,psi2,ratio,tg_ratio,outcome,n21,n23,n24,c2_star,c1_star,margin_angle,"
            "margin_ratio\n");
        header_done = true;
      }
      ++filled;
    }
    std::vector<std::thread> workers;
    for (std::size_t i = 1; i < filled; ++i) {
      workers.emplace_back([&, i] { classify_rows(chunks[i], outputs[i].text); });
    }
    if (filled > 0) classify_rows(chunks[0], outputs[0].text);
    for (std::thread& worker : workers) worker.join();
    for (std::size_t i = 0; i < filled; ++i) write_all(outputs[i].text);
  }
  return 0;
}
