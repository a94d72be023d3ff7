#include "bt/core/errors.hpp"

#include <algorithm>
#include <numeric>

namespace talon::bt {
namespace {

std::string JoinDiagnostics(const std::vector<Diagnostic>& diagnostics) {
  std::string text;
  for (const Diagnostic& diagnostic : diagnostics) {
    if (!text.empty()) text += '\n';
    text += diagnostic.ToString();
  }
  return text;
}

int EditDistance(const std::string& a, const std::string& b) {
  std::vector<int> previous(b.size() + 1);
  std::vector<int> current(b.size() + 1);
  std::iota(previous.begin(), previous.end(), 0);
  for (size_t i = 1; i <= a.size(); ++i) {
    current[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

}  // namespace

std::string SourceLocation::ToString() const {
  std::string text = file.empty() ? std::string("<string>") : file;
  if (line > 0) {
    text += ':' + std::to_string(line);
    if (column > 0) text += ':' + std::to_string(column);
  }
  return text;
}

std::string Diagnostic::ToString() const {
  return location.ToString() + ": error: " + message;
}

LoadError::LoadError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(JoinDiagnostics(diagnostics)), diagnostics_(std::move(diagnostics)) {}

LoadError::LoadError(SourceLocation location, std::string message)
    : LoadError(std::vector<Diagnostic>{Diagnostic{std::move(location), std::move(message)}}) {}

std::string TickError::ToString() const {
  return "node '" + path + "' (" + registration_id + ", uid " + std::to_string(uid) +
         "): " + message;
}

std::string NearestName(const std::string& word, const std::vector<std::string>& candidates) {
  // No typo of a name is this long; measuring one against every candidate would cost
  // its length times theirs, which for a 16 MB tag is minutes.
  constexpr std::size_t kMaxWordLength = 128;
  if (word.size() > kMaxWordLength) return std::string();
  // A third of the word's length catches typos without suggesting unrelated names.
  const int limit = std::max(2, static_cast<int>(word.size()) / 3);
  std::string best;
  int best_distance = 0;
  for (const std::string& candidate : candidates) {
    // The distance is at least the difference in lengths: skip what cannot be within the limit.
    const auto length_gap = static_cast<int>(std::max(word.size(), candidate.size()) -
                                             std::min(word.size(), candidate.size()));
    if (length_gap > limit) continue;
    const int distance = EditDistance(word, candidate);
    if (best.empty() || distance < best_distance) {
      best = candidate;
      best_distance = distance;
    }
  }
  return (!best.empty() && best_distance <= limit) ? best : std::string();
}

std::string DidYouMean(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string nearest = NearestName(word, candidates);
  return nearest.empty() ? std::string() : "; did you mean '" + nearest + "'?";
}

}  // namespace talon::bt
