// SPDX-License-Identifier: Apache-2.0
// The synthesizable sources obey the HLS coding rules (issue: HLS core): no
// floating point, no heap, no exceptions, no recursion, no unbounded loops,
// no standard containers; the C++14 compile of them is the atmd_hls target
// itself (CXX_STANDARD 14, see hls/CMakeLists.txt). Host-side code lives in
// host/, outside this walk; the fixed-point type's test-only conversions are
// excluded: fixed_point.hpp confines double to construction and to_double().
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace {

namespace fs = std::filesystem;

std::string strip_comments(const std::string& src) {
  std::string out;
  for (size_t i = 0; i < src.size(); ++i) {
    if (src.compare(i, 2, "//") == 0) {
      while (i < src.size() && src[i] != '\n') ++i;
      out += '\n';
    } else if (src.compare(i, 2, "/*") == 0) {
      i = src.find("*/", i + 2);
      if (i == std::string::npos) break;
      ++i;
    } else {
      out += src[i];
    }
  }
  return out;
}

std::vector<fs::path> synthesizable_sources() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(ATMD_SOURCE_DIR) / "hls"))
    if (e.is_regular_file() && (e.path().extension() == ".hpp" || e.path().extension() == ".cpp"))
      files.push_back(e.path());
  return files;
}

TEST(HlsLint, SynthesizableSourcesUseNoForbiddenConstructs) {
  const std::vector<std::pair<std::regex, const char*>> rules = {
      {std::regex(R"(\b(float|double|long double)\b)"), "floating point"},
      {std::regex(R"(\b\d+\.\d*([eE][-+]?\d+)?\b|\b\d+[eE][-+]?\d+\b)"), "floating-point literal"},
      {std::regex(R"(\bnew\b|\bdelete\b|\bmalloc\b|\bfree\s*\()"), "heap"},
      {std::regex(R"(\bthrow\b|\btry\b|\bcatch\b)"), "exceptions"},
      {std::regex(R"(\bwhile\s*\(|\bgoto\b)"), "unbounded loop"},
      {std::regex(R"(std::(vector|string|map|list|function|unique_ptr|shared_ptr))"),
       "std container"},
      {std::regex(R"(#include\s*<(iostream|cstdio|vector|string|memory|functional)>)"),
       "host header"},
  };
  const auto files = synthesizable_sources();
  ASSERT_GE(files.size(), 10u);
  for (const auto& f : files) {
    std::ifstream in(f);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string code = strip_comments(ss.str());
    for (const auto& [re, what] : rules) {
      std::smatch m;
      EXPECT_FALSE(std::regex_search(code, m, re))
          << f.filename() << ": " << what << ": '" << (m.empty() ? "" : m.str()) << "'";
    }
  }
}

TEST(HlsLint, NoFunctionCallsItself) {
  // Recursion check: a function body must not call its own name. Template
  // blocks are small, so a name-in-body test over each definition suffices.
  const std::regex def(R"(\n[A-Za-z_][\w:<>, ]*\s+(\w+)\s*\([^;{]*\)\s*(const\s*)?\{)");
  for (const auto& f : synthesizable_sources()) {
    std::ifstream in(f);
    std::stringstream ss;
    ss << in.rdbuf();
    // A leading newline lets the definition pattern match on the first line
    // (appended rather than concatenated: GCC 12 warns falsely on "\n" + s).
    std::string code(1, '\n');
    code += strip_comments(ss.str());
    for (auto it = std::sregex_iterator(code.begin(), code.end(), def);
         it != std::sregex_iterator(); ++it) {
      const std::string name = (*it)[1];
      if (name == "if" || name == "for" || name == "switch") continue;
      // Body: from the brace to its match.
      const size_t p = static_cast<size_t>(it->position(0) + it->length(0));
      size_t q = p;
      for (int depth = 1; q < code.size() && depth > 0; ++q)
        depth += code[q] == '{' ? 1 : code[q] == '}' ? -1 : 0;
      const std::string body = code.substr(p, q - p);
      EXPECT_FALSE(std::regex_search(body, std::regex("\\b" + name + "\\s*\\(")))
          << f.filename() << ": " << name << " calls itself";
    }
  }
}

}  // namespace
