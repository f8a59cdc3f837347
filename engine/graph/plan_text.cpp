#include "engine/graph/plan_text.h"

#include <algorithm>
#include <cstdio>
#include <initializer_list>
#include <numeric>
#include <string_view>
#include <vector>

#include "engine/core/limits.h"
#include "engine/core/names.h"

namespace fx::graph {
namespace {

// Left-aligned columns two spaces apart, indented by two; no trailing spaces. Columns are padded
// to their widest cell up to limits::kPlanTextColumn: one long name must not pad every line of
// a 100,000-row table with as many spaces (a longer cell just pushes its line's next columns).
//
// The cells are kept end to end in one string (a 100,000-pass plan has 700,000 of them; as a
// string each, every cell cost 32 bytes or an allocation of its own) and the text is written
// into one string reserved at about its final size.
class Table {
 public:
  explicit Table(std::initializer_list<std::string_view> header) : columns_(header.size()) {
    add(header);
  }
  // One row of exactly as many cells as the header.
  void add(std::initializer_list<std::string_view> row) {
    for (std::string_view cell : row) {
      cells_ += cell;
      ends_.push_back(cells_.size());
    }
  }

  [[nodiscard]] std::string text() const {
    std::vector<size_t> widths(columns_, 0);
    for (size_t c = 0; c < ends_.size(); ++c)
      widths[c % columns_] =
          std::max(widths[c % columns_], std::min(cell(c).size(), limits::kPlanTextColumn));
    std::string out;
    out.reserve(cells_.size() + (ends_.size() / columns_) * 3 +
                std::accumulate(widths.begin(), widths.end(), size_t(0)) * ends_.size() / columns_);
    for (size_t c = 0; c < ends_.size(); ++c) {
      const size_t column = c % columns_;
      const std::string_view v = cell(c);
      if (column == 0) out += ' ';
      out += ' ';
      out += v;
      if (column + 1 < columns_) {
        out.append(widths[column] - std::min(widths[column], v.size()) + 1, ' ');
      } else {
        while (!out.empty() && out.back() == ' ') out.pop_back();
        out += '\n';
      }
    }
    return out;
  }

 private:
  [[nodiscard]] std::string_view cell(size_t c) const {
    const size_t begin = c == 0 ? 0 : ends_[c - 1];
    return std::string_view(cells_).substr(begin, ends_[c] - begin);
  }

  size_t columns_;
  std::string cells_;
  std::vector<size_t> ends_;  // where each cell ends in cells_, row by row
};

// At most limits::kPlanTextListed names, then how many more there are: the text plan of a
// pass with 100,000 inputs grew past 12 GB when every name was listed (and padded).
std::string join(const std::vector<std::string>& items) {
  if (items.empty()) return "-";
  if (items.size() <= limits::kPlanTextListed) return joinNames(items);
  const std::vector<std::string> shown(items.begin(), items.begin() + limits::kPlanTextListed);
  return joinNames(shown) + " and " + std::to_string(items.size() - limits::kPlanTextListed) +
         " more";
}

std::string nameList(const Plan& plan, const std::vector<int>& indices) {
  std::vector<std::string> out;
  for (int i : indices)
    out.push_back(i >= 0 && i < int(plan.resources.size()) ? plan.resources[size_t(i)].name : "?");
  return join(out);
}

// A pass's reads, writes or modifies, with the version of each resource that has several:
// "depth@0" read, "depth@1" written, "depth@1 (modifies @0)", "scene.color@0 (incoming)".
void versioned(const Plan& plan, int pass, const std::vector<int>& indices, char list,
               std::vector<std::string>& out) {
  for (int r : indices) {
    if (r < 0 || r >= int(plan.resources.size())) {
      out.push_back("?");
      continue;
    }
    const PlanResource& res = plan.resources[size_t(r)];
    const size_t n = res.versions.size();
    if (n < 2) {
      out.push_back(res.name + (list == 'm' ? " (modifies)" : ""));
      continue;
    }
    if (list == 'r') {
      const int v = plan.versionReadBy(r, pass);
      const bool incoming = v == 0 && res.versions[0].how == PlanVersion::How::incoming;
      out.push_back(versionLabel(res.name, n, v) + (incoming ? " (incoming)" : ""));
      continue;
    }
    int made = -1;
    for (size_t v = 0; v < n; ++v)
      if (res.versions[v].writer == pass) made = int(v);
    out.push_back(versionLabel(res.name, n, made) +
                  (list == 'm' ? " (modifies @" + std::to_string(made - 1) + ")" : ""));
  }
}

std::string size(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

std::string passesTable(const Plan& plan) {
  Table table({"#", "pass", "kind", "effect", "reads", "writes", "status"});
  for (size_t i = 0; i < plan.passes.size(); ++i) {
    const PlanPass& p = plan.passes[i];
    std::vector<std::string> status;
    if (p.culled) status.push_back("culled");
    if (p.sideEffect) status.push_back("side effect");
    if (p.mode != PassMode::auto_) {
      const std::string mode(passModeName(p.mode));
      status.push_back(p.modeReason.empty() ? mode : mode + " (" + p.modeReason + ")");
    }
    if (!p.fused.empty()) status.push_back("fused " + std::to_string(p.fused.size()) + " passes");
    if (!p.fuseNote.empty()) status.push_back(p.fuseNote);
    if (!p.tileNote.empty()) status.push_back(p.tileNote);
    if (p.bounds)
      status.push_back(p.bounds->empty()
                           ? "bounds empty"
                           : "bounds " + size(p.bounds->width(), p.bounds->height()) + " at " +
                                 std::to_string(p.bounds->x0) + "," + std::to_string(p.bounds->y0));
    std::vector<std::string> reads, writes;
    versioned(plan, int(i), p.reads, 'r', reads);
    versioned(plan, int(i), p.writes, 'w', writes);
    versioned(plan, int(i), p.modifies, 'm', writes);
    table.add({std::to_string(i), p.name, passKindName(p.kind), p.effect.empty() ? "-" : p.effect,
               join(reads), join(writes), status.empty() ? "" : join(status)});
  }
  return table.text();
}

// "6 levels", "4 layers", "4 layers of 6 levels".
std::string subresourceCounts(int levels, int layers) {
  const std::string lv = std::to_string(levels) + " levels";
  if (layers <= 1) return lv;
  const std::string ly = std::to_string(layers) + " layers";
  return levels <= 1 ? ly : ly + " of " + lv;
}

void resourceRow(const PlanResource& r, bool leaf, Table& table) {
  std::vector<std::string> notes;
  if (r.imported) notes.push_back("imported");
  if (r.history) notes.push_back("history");
  if (r.mips) notes.push_back("mips");
  if (r.childCount() > 0) notes.push_back(subresourceCounts(r.levels, r.layers));
  if (r.culled) notes.push_back("culled");
  if (r.versions.size() > 1) notes.push_back(std::to_string(r.versions.size()) + " versions");
  const std::string lifetime =
      r.first < 0 ? "-" : std::to_string(r.first) + ".." + std::to_string(r.last);
  // A level or layer sits indented under its texture, whose format and texture it shares.
  std::string physical = r.physical >= 0 ? "#" + std::to_string(r.physical) : "-";
  if (leaf) physical.clear();
  table.add({leaf ? "  " + r.name : r.name, leaf ? "" : formatName(r.format),
             size(r.width, r.height), physical, lifetime, notes.empty() ? "" : join(notes)});
}

std::string resourcesTable(const Plan& plan) {
  Table table({"resource", "format", "size", "physical", "lifetime", "notes"});
  for (const PlanResource& r : plan.resources) {
    if (r.parent >= 0) continue;
    resourceRow(r, false, table);
    for (int k = 0; k < r.childCount(); ++k)
      resourceRow(plan.resources[size_t(r.firstChild + k)], true, table);
  }
  return table.text();
}

// The storage's format, and the views of other formats its residents see it through.
std::string storageAndViews(const PhysicalTexture& t) {
  std::string out(formatName(t.format));
  if (t.views.empty()) return out;
  std::vector<std::string> others;
  for (Format f : t.views) others.emplace_back(formatName(f));
  return out + " (" + std::to_string(viewClassBits(t.format)) + "-bit; views " + join(others) + ")";
}

std::string physicalTable(const Plan& plan) {
  Table table({"id", "storage", "size", "bytes", "resources"});
  for (const PhysicalTexture& t : plan.physical) {
    std::string placed = nameList(plan, t.resources);
    if (t.history) placed += " (history, double-buffered)";
    if (t.mips) placed += " (mip chain)";
    if (t.levels > 1 || t.layers > 1) placed += " (" + subresourceCounts(t.levels, t.layers) + ")";
    table.add({"#" + std::to_string(t.id), storageAndViews(t), size(t.width, t.height),
               humanBytes(t.bytes), placed});
  }
  return table.text();
}

std::string memoryLine(const Plan& plan) {
  std::string out = "memory: " + humanBytes(plan.physicalBytes) + " physical, " +
                    humanBytes(plan.unaliasedBytes) + " unaliased";
  if (plan.unaliasedBytes > 0) {
    char ratio[64];
    std::snprintf(ratio, sizeof ratio, " (ratio %.2f",
                  double(plan.physicalBytes) / double(plan.unaliasedBytes));
    out += ratio;
    if (plan.physicalBytes < plan.unaliasedBytes)
      out += ", aliasing saves " + humanBytes(plan.unaliasedBytes - plan.physicalBytes);
    out += ")";
  }
  if (plan.peakLiveBytes > 0)
    out += "; at most " + humanBytes(plan.peakLiveBytes) + " alive at once";
  return out + "\n";
}

}  // namespace

std::string humanBytes(uint64_t bytes) {
  if (bytes < 1024) return std::to_string(bytes) + " B";
  const char* units[] = {"KiB", "MiB", "GiB", "TiB"};
  double v = double(bytes) / 1024.0;
  int unit = 0;
  while (v >= 1024.0 && unit < 3) {
    v /= 1024.0;
    ++unit;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f %s", v, units[unit]);
  return buf;
}

std::string planToText(const Plan& plan) {
  int culled = 0, leaves = 0;
  for (const PlanPass& p : plan.passes) culled += p.culled ? 1 : 0;
  for (const PlanResource& r : plan.resources) leaves += r.parent >= 0 ? 1 : 0;
  std::string out = "plan " + size(plan.width, plan.height) + ": " +
                    std::to_string(plan.passes.size()) + " passes (" + std::to_string(culled) +
                    " culled), " + std::to_string(plan.resources.size() - size_t(leaves)) +
                    " resources, " + std::to_string(plan.physical.size()) + " physical textures\n";
  // Each table is appended, never concatenated first: a table may be megabytes.
  const auto section = [&](const std::string& title, bool empty, auto table) {
    out += "\n" + title + "\n";
    out += empty ? "  (none)\n" : table(plan);
  };
  section("passes (execution order)", plan.passes.empty(), passesTable);
  section("resources", plan.resources.empty(), resourcesTable);
  section("physical textures (aliasing by " + std::string(aliasStrategyName(plan.alias)) + ")",
          plan.physical.empty(), physicalTable);
  out += "\n" + memoryLine(plan);
  out += "scene buffers: " +
         (plan.sceneBuffers.empty() ? std::string("none") : joinNames(plan.sceneBuffers)) + "\n";
  if (!plan.notes.empty()) out += "\nnotes\n";
  for (const PlanNote& n : plan.notes)
    out +=
        std::string(n.kind == PlanNote::Kind::warning ? "  warning: " : "  note: ") + n.text + "\n";
  return out;
}

}  // namespace fx::graph
