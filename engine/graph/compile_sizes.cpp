// Phase 2, sizes: resolve every resource's width and height.
//
//   viewport  side = max(1, floor(viewport_side * scale + 1e-9))
//   relative  side = max(1, floor(base_side * scale + 1e-9)), base = the named resource, resolved
//   absolute  side = as given
//
// floor with max(1, .) is GL's mip rule, so a chain of 0.5 scales matches a mip pyramid. The 1e-9
// absorbs binary rounding: 0.1 * 30 is 2.9999999999999996 in doubles and must give 3. Scales must
// be > 0 and finite; every resolved side must lie in 1..kMaxTextureSide. Relative sizes form chains
// that are walked iteratively (no recursion depth limit); a cycle is reported once, naming its
// members, and resources that depend on a failed one fail silently rather than repeat the error.
#include <cmath>
#include <cstdio>

#include "engine/graph/compile_state.h"

namespace fx::graph::detail {
namespace {

enum class Mark : uint8_t { unvisited, inProgress, done, failed };

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string side(double v) {
  if (v < 1e15) return std::to_string(static_cast<long long>(v));
  return number(v);
}

bool validScale(double v) { return std::isfinite(v) && v > 0; }

struct Resolver {
  CompileState& s;
  bool viewportOk;
  std::vector<Mark> mark;
  std::vector<int> walk;  // resolve()'s explicit stack, kept between calls to reuse its memory

  // Checks r's own spec, independent of any base, so every bad spec is reported.
  bool specValid(int r) {
    const ResourceDesc& res = *s.resources[r];
    const SizeSpec& size = res.size;
    if (size.mode == SizeSpec::Mode::absolute) {
      if (size.width >= 1 && size.height >= 1) return true;
      s.error(ErrorId::size_side_zero, res.loc,
              "resource " + quoted(res.name) + " has size " + std::to_string(size.width) + "x" +
                  std::to_string(size.height) + "; each side must be at least 1");
      return false;
    }
    bool ok = true;
    if (!validScale(size.scaleX) || !validScale(size.scaleY)) {
      s.error(ErrorId::size_scale_not_positive, res.loc,
              "resource " + quoted(res.name) + " has scale " + number(size.scaleX) + "x" +
                  number(size.scaleY) + "; a scale must be greater than 0");
      ok = false;
    }
    if (size.mode == SizeSpec::Mode::relative && s.resourceIndex.find(size.relativeTo) < 0) {
      s.error(ErrorId::size_relative_unknown, res.loc,
              "resource " + quoted(res.name) + " is sized relative to unknown resource " +
                  quoted(size.relativeTo));
      ok = false;
    }
    return ok;
  }

  // Resolves r (with a valid spec) against a base size; reports a side over the limit.
  bool apply(int r, double baseW, double baseH) {
    const ResourceDesc& res = *s.resources[r];
    const SizeSpec& size = res.size;
    double w = size.width, h = size.height;
    if (size.mode != SizeSpec::Mode::absolute) {
      w = std::max(1.0, std::floor(baseW * size.scaleX + 1e-9));
      h = std::max(1.0, std::floor(baseH * size.scaleY + 1e-9));
    }
    if (w > kMaxTextureSide || h > kMaxTextureSide) {
      s.error(ErrorId::size_too_large, res.loc,
              "resource " + quoted(res.name) + " resolves to " + side(w) + "x" + side(h) +
                  ", over the limit of " + std::to_string(kMaxTextureSide) + " per side");
      return false;
    }
    s.width[r] = int(w);
    s.height[r] = int(h);
    return true;
  }

  void reportCycle(const std::vector<int>& stack, size_t from) {
    // Start the message at the member declared first so it does not depend on the walk.
    size_t start = from;
    for (size_t i = from; i < stack.size(); ++i)
      if (stack[i] < stack[start]) start = i;
    std::string text = "size cycle: ";
    const size_t n = stack.size() - from;
    for (size_t k = 0; k <= n; ++k) {
      size_t i = from + (start - from + k) % n;
      text += (k ? " -> " : "") + s.resources[stack[i]]->name;
    }
    s.error(ErrorId::size_cycle, s.resources[stack[start]]->loc, text);
  }

  // Walks the relative chain starting at r with an explicit stack.
  void resolve(int root) {
    walk.clear();
    walk.push_back(root);
    mark[root] = Mark::inProgress;
    while (!walk.empty()) {
      const int r = walk.back();
      const ResourceDesc& res = *s.resources[r];
      if (mark[r] != Mark::inProgress) {  // already failed as part of a cycle
        walk.pop_back();
        continue;
      }
      if (res.size.mode != SizeSpec::Mode::relative) {
        bool viewport = res.size.mode == SizeSpec::Mode::viewport;
        bool ok = (viewport && !viewportOk) ? false : apply(r, s.viewportWidth, s.viewportHeight);
        mark[r] = ok ? Mark::done : Mark::failed;
        walk.pop_back();
        continue;
      }
      const int base = s.resourceIndex.find(res.size.relativeTo);  // specValid checked it
      switch (mark[base]) {
        case Mark::unvisited:
          mark[base] = Mark::inProgress;
          walk.push_back(base);
          break;
        case Mark::done:
          mark[r] = apply(r, s.width[base], s.height[base]) ? Mark::done : Mark::failed;
          walk.pop_back();
          break;
        case Mark::failed:
          mark[r] = Mark::failed;
          walk.pop_back();
          break;
        case Mark::inProgress: {  // base is on the stack: the members from base up form a cycle
          size_t from = walk.size() - 1;
          while (walk[from] != base) --from;
          reportCycle(walk, from);
          for (size_t i = from; i < walk.size(); ++i) mark[walk[i]] = Mark::failed;
          walk.resize(from);
          break;
        }
      }
    }
  }
};

}  // namespace

void resolveSizes(CompileState& s) {
  const int n = s.resourceCount();
  s.width.assign(n, 0);
  s.height.assign(n, 0);
  auto inRange = [](int v) { return v >= 1 && v <= kMaxTextureSide; };
  Resolver resolver{s,
                    inRange(s.viewportWidth) && inRange(s.viewportHeight),
                    std::vector<Mark>(n, Mark::unvisited),
                    {}};
  for (int r = 0; r < n; ++r)
    if (!resolver.specValid(r)) resolver.mark[r] = Mark::failed;
  for (int r = 0; r < n; ++r)
    if (resolver.mark[r] == Mark::unvisited) resolver.resolve(r);
  checkLevelCounts(s);
}

}  // namespace fx::graph::detail
