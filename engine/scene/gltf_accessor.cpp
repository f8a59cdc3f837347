// Accessors to arrays, with every byte range checked against its bufferView and buffer (a
// hostile count or stride must not read past the data), all component types, normalised ints
// per the spec's formulas, byteStride, and sparse substitution.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "engine/scene/gltf_internal.h"

namespace fx::scene::detail {

namespace {

int componentSize(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;  // INT and DOUBLE are not glTF 2.0 accessor types
  }
}

int typeComponents(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;  // MAT2/MAT3 have column padding and no use here
  }
}

// One component as a float; normalised per glTF 2.0 section 3.11.
float decode(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const auto v = float(int8_t(*p));
      return normalized ? std::max(v / 127.0f, -1.0f) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? *p / 255.0f : float(*p);
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? float(v) / 65535.0f : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return float(v);
    }
    default: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

uint32_t decodeUint(const unsigned char* p, int type) {
  if (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) return *p;
  if (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
    uint16_t v;
    std::memcpy(&v, p, 2);
    return v;
  }
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

// `count` elements of `elemSize` bytes every `stride` from `offset` in bufferView `view`.
Result<const unsigned char*> span(const Context& ctx, int view, size_t offset, size_t count,
                                  size_t elemSize, size_t stride, const std::string& pointer,
                                  const std::string& what) {
  const tinygltf::Model& m = *ctx.model;
  if (view < 0 || size_t(view) >= m.bufferViews.size())
    return ctx.error(ErrorId::gltf_missing_object, pointer,
                     what + ": bufferView " + std::to_string(view) + " does not exist");
  const tinygltf::BufferView& bv = m.bufferViews[size_t(view)];
  if (bv.buffer < 0 || size_t(bv.buffer) >= m.buffers.size())
    return ctx.error(ErrorId::gltf_missing_object, pointer,
                     what + ": bufferView " + std::to_string(view) + " has no buffer");
  const size_t have = m.buffers[size_t(bv.buffer)].data.size();
  // count <= 2^26 and stride <= 252, so only a huge offset could overflow; it is checked first.
  const size_t need =
      offset > kMaxBufferBytes ? ~size_t(0) : offset + stride * (count - 1) + elemSize;
  if (bv.byteOffset > have || bv.byteLength > have - bv.byteOffset || need > bv.byteLength)
    return ctx.error(ErrorId::gltf_accessor_bounds, pointer,
                     what + " needs " + std::to_string(need) + " bytes of bufferView " +
                         std::to_string(view) + ", which has " + std::to_string(bv.byteLength));
  return m.buffers[size_t(bv.buffer)].data.data() + bv.byteOffset + offset;
}

// The view's byteStride, or tight packing; an unknown view is reported by span().
size_t byteStride(const Context& ctx, int view, size_t elem) {
  if (view < 0 || size_t(view) >= ctx.model->bufferViews.size()) return elem;
  const size_t s = ctx.model->bufferViews[size_t(view)].byteStride;
  return s ? s : elem;
}

// Checks an accessor reference; returns the accessor.
Result<const tinygltf::Accessor*> lookup(const Context& ctx, int index, const std::string& where,
                                         const std::string& what) {
  if (index < 0 || size_t(index) >= ctx.model->accessors.size())
    return ctx.error(ErrorId::gltf_missing_object, where,
                     what + ": accessor " + std::to_string(index) + " does not exist");
  const tinygltf::Accessor& a = ctx.model->accessors[size_t(index)];
  if (a.count < 1 || a.count > kMaxAccessorCount)
    return ctx.error(ErrorId::gltf_accessor_invalid, ptr("accessors", size_t(index)),
                     "accessor count out of range");
  // The total over every read, so many references to one big accessor can't multiply it.
  ctx.componentsRead += a.count * size_t(std::max(typeComponents(a.type), 1));
  if (ctx.componentsRead > kMaxTotalComponents)
    return ctx.error(ErrorId::gltf_limit, where,
                     what + ": the file's accessors add up to more than " +
                         std::to_string(kMaxTotalComponents) + " numbers");
  return &a;
}

}  // namespace

Result<Floats> readFloats(const Context& ctx, int index, std::initializer_list<int> allowed,
                          const std::string& where, const std::string& what) {
  auto found = lookup(ctx, index, where, what);
  if (!found) return found.errors();
  const tinygltf::Accessor& a = *found.value();
  const std::string at = ptr("accessors", size_t(index));
  const int comps = typeComponents(a.type);
  const int csize = componentSize(a.componentType);
  if (std::find(allowed.begin(), allowed.end(), comps) == allowed.end() || csize == 0)
    return ctx.error(
        ErrorId::gltf_accessor_invalid, at,
        what + ": accessor " + std::to_string(index) + " has the wrong type or component type");
  Floats out;
  out.components = comps;
  out.count = a.count;
  out.v.assign(a.count * size_t(comps), 0.0f);
  const size_t elem = size_t(csize) * size_t(comps);
  auto readInto = [&](const unsigned char* p, size_t element) {
    for (int c = 0; c < comps; ++c)
      out.v[element * size_t(comps) + size_t(c)] =
          decode(p + size_t(c) * size_t(csize), a.componentType, a.normalized);
  };
  if (a.bufferView >= 0) {
    const size_t stride = byteStride(ctx, a.bufferView, elem);
    if (stride < elem)
      return ctx.error(ErrorId::gltf_accessor_invalid, at,
                       what + ": byteStride " + std::to_string(stride) +
                           " is smaller than an element (" + std::to_string(elem) + ")");
    auto base = span(ctx, a.bufferView, a.byteOffset, a.count, elem, stride, at, what);
    if (!base) return base.errors();
    for (size_t i = 0; i < a.count; ++i) readInto(base.value() + i * stride, i);
  }
  if (a.sparse.isSparse) {
    const auto& s = a.sparse;
    const int isize = componentSize(s.indices.componentType);
    if (s.count < 1 || size_t(s.count) > a.count || isize == 0 ||
        s.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
      return ctx.error(ErrorId::gltf_accessor_invalid, at,
                       what + ": bad sparse count or index type");
    auto idx = span(ctx, s.indices.bufferView, size_t(std::max(s.indices.byteOffset, 0)),
                    size_t(s.count), size_t(isize), size_t(isize), at, what + " (sparse indices)");
    if (!idx) return idx.errors();
    auto val = span(ctx, s.values.bufferView, size_t(std::max(s.values.byteOffset, 0)),
                    size_t(s.count), elem, elem, at, what + " (sparse values)");
    if (!val) return val.errors();
    for (size_t k = 0; k < size_t(s.count); ++k) {
      const uint32_t i = decodeUint(idx.value() + k * size_t(isize), s.indices.componentType);
      if (i >= a.count)
        return ctx.error(ErrorId::gltf_accessor_invalid, at,
                         what + ": sparse index " + std::to_string(i) + " is out of range");
      readInto(val.value() + k * elem, i);
    }
  }
  for (float f : out.v)
    if (!std::isfinite(f))
      return ctx.error(ErrorId::gltf_accessor_invalid, at,
                       what + ": accessor holds NaN or infinity");
  return out;
}

Result<std::vector<uint32_t>> readUints(const Context& ctx, int index, int components,
                                        const std::string& where, const std::string& what) {
  auto found = lookup(ctx, index, where, what);
  if (!found) return found.errors();
  const tinygltf::Accessor& a = *found.value();
  const std::string at = ptr("accessors", size_t(index));
  const int csize = componentSize(a.componentType);
  if (typeComponents(a.type) != components || a.normalized || csize == 0 ||
      a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
      a.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
      a.componentType == TINYGLTF_COMPONENT_TYPE_SHORT)
    return ctx.error(ErrorId::gltf_accessor_invalid, at,
                     what + ": accessor " + std::to_string(index) + " must hold unsigned integers");
  // Sparse integer accessors go through the float path: exact below 2^24, far above any count.
  if (a.sparse.isSparse || a.bufferView < 0) {
    auto f = readFloats(ctx, index, {components}, where, what);
    if (!f) return f.errors();
    return std::vector<uint32_t>(f->v.begin(), f->v.end());
  }
  const size_t elem = size_t(csize) * size_t(components);
  const size_t stride = byteStride(ctx, a.bufferView, elem);
  if (stride < elem)
    return ctx.error(ErrorId::gltf_accessor_invalid, at,
                     what + ": byteStride is smaller than an element");
  auto base = span(ctx, a.bufferView, a.byteOffset, a.count, elem, stride, at, what);
  if (!base) return base.errors();
  std::vector<uint32_t> out(a.count * size_t(components));
  for (size_t i = 0; i < a.count; ++i)
    for (int c = 0; c < components; ++c)
      out[i * size_t(components) + size_t(c)] =
          decodeUint(base.value() + i * stride + size_t(c * csize), a.componentType);
  return out;
}

}  // namespace fx::scene::detail
