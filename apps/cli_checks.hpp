// Command-line limits and checks shared by the subcommands: the options several commands take
// (--seed, --threads, terrain counts) are declared with the same limits everywhere, and a bad
// value is a CLI11 parse error naming the option (exit 2). Output paths are checked before any
// work with check_output_file / check_output_directory (core/io.hpp).
#pragma once

#include <CLI/CLI.hpp>
#include <charconv>
#include <cstdint>
#include <string>

namespace lrwalk::app {

/// Largest number of trials (terrains) of one batch: eval --terrains, tournament --terrains and
/// --tournament-terrains, calibrate --max-trials. Every outcome is held in memory.
inline constexpr int kMaxTrials = 1'000'000;
/// Largest thread count of --threads / -j.
inline constexpr int kMaxThreads = 4096;

/// A seed: a decimal integer in [0, 2^64 - 1]. CLI11 would read "-1" as 2^64 - 1; this refuses it.
inline CLI::Validator seed_check() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        std::uint64_t x = 0;
        const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
        if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size())
          return "expected a seed, an integer in [0, 18446744073709551615], got '" + s + "'";
        return "";
      },
      "SEED in [0, 2^64-1]");
}

/// Adds a seed option (names e.g. "--seed,-s") with seed_check.
inline CLI::Option* add_seed_option(CLI::App& sub, const std::string& names, std::uint64_t& seed,
                                    const std::string& help) {
  return sub.add_option(names, seed, help)->check(seed_check());
}

/// Adds --threads,-j with the range [0, kMaxThreads] (0: all cores). A default outside the range
/// (-1: "the config's") stays possible, since checks apply to given values only.
inline CLI::Option* add_threads_option(CLI::App& sub, int& threads, const std::string& help) {
  return sub.add_option("--threads,-j", threads, help)->check(CLI::Range(0, kMaxThreads));
}

/// Adds --simd auto|off: 2D trials batched on SIMD lanes (the CPU's widest kernel) or one at a
/// time. Results do not depend on it.
inline CLI::Option* add_simd_option(CLI::App& sub, std::string& simd) {
  return sub
      .add_option("--simd", simd,
                  "2D trials several at once on SIMD lanes (auto: the CPU's widest kernel, as "
                  "`lrwalk --version` says) or one at a time (off); the results do not depend on "
                  "it (default: the config's simd, auto)")
      ->check(CLI::IsMember({"auto", "off"}));
}

/// Adds a trial-count option with the range [lo, kMaxTrials].
inline CLI::Option* add_trials_option(CLI::App& sub, const std::string& names, int& n,
                                      const std::string& help, int lo = 1) {
  return sub.add_option(names, n, help)->check(CLI::Range(lo, kMaxTrials));
}

}  // namespace lrwalk::app
