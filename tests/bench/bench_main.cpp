// Runs every benchmark, then prints the speed-up of Edi's fuzzy engine over fuzzylite for
// each pair BM_Edi_X/N and BM_Fuzzylite_X/N measured in the same run.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>

namespace {

class RatioReporter : public benchmark::ConsoleReporter {
public:
  void ReportRuns(const std::vector<Run>& runs) override {
    // With --benchmark_repetitions, the median stands for the benchmark; else its one run.
    for (const auto& r : runs) {
      if (r.error_occurred) continue;
      if (r.run_type == Run::RT_Iteration && !cpu_ns_.count(r.run_name.str()))
        cpu_ns_[r.run_name.str()] = r.GetAdjustedCPUTime();
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median")
        cpu_ns_[r.run_name.str()] = r.GetAdjustedCPUTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void print_ratios() const {
    for (const auto& [name, ours] : cpu_ns_) {
      if (name.rfind("BM_Edi_", 0) != 0) continue;
      const std::string peer = "BM_Fuzzylite_" + name.substr(7);
      const auto it = cpu_ns_.find(peer);
      if (it == cpu_ns_.end() || ours <= 0) continue;
      std::printf("speed-up %-28s fuzzylite %9.0f ns / edi %7.0f ns = %5.1fx\n", name.substr(7).c_str(), it->second,
                  ours, it->second / ours);
    }
  }

private:
  std::map<std::string, double> cpu_ns_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_ratios();
  benchmark::Shutdown();
  return 0;
}
