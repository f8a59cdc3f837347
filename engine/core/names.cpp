#include "engine/core/names.h"

#include <algorithm>
#include <cctype>

#include "engine/core/error_text.h"

namespace fx {
namespace {

char lower(char c) { return char(std::tolower(static_cast<unsigned char>(c))); }

}  // namespace

int editDistance(std::string_view a, std::string_view b) {
  const size_t n = a.size(), m = b.size();
  // Three rows suffice for the transposition rule.
  std::vector<int> prev2(m + 1), prev(m + 1), cur(m + 1);
  for (size_t j = 0; j <= m; ++j) prev[j] = int(j);
  for (size_t i = 1; i <= n; ++i) {
    cur[0] = int(i);
    for (size_t j = 1; j <= m; ++j) {
      const int cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
          lower(a[i - 2]) == lower(b[j - 1]))
        cur[j] = std::min(cur[j], prev2[j - 2] + 1);
    }
    std::swap(prev2, prev);
    std::swap(prev, cur);
  }
  return prev[m];
}

std::optional<std::string> closestName(std::string_view word,
                                       const std::vector<std::string_view>& candidates) {
  std::optional<std::string> best;
  int bestDistance = 0;
  for (std::string_view c : candidates) {
    if (c == word) continue;  // suggesting the word itself helps nobody
    const int d = editDistance(word, c);
    const int allowed = std::max<int>(1, int(std::max(word.size(), c.size()) / 3));
    if (d > allowed) continue;
    if (!best || d < bestDistance) {
      best = std::string(c);
      bestDistance = d;
    }
  }
  return best;
}

std::string didYouMean(std::string_view word, const std::vector<std::string_view>& candidates) {
  const auto best = closestName(word, candidates);
  return best ? "; did you mean '" + *best + "'?" : std::string();
}

std::string didYouMean(std::string_view word, const std::vector<std::string>& candidates) {
  return didYouMean(word, std::vector<std::string_view>(candidates.begin(), candidates.end()));
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string quotedList(const std::vector<std::string_view>& names) {
  std::string out;
  for (std::string_view n : names) out += (out.empty() ? "" : ", ") + quoteValue(n);
  return out;
}

}  // namespace fx
