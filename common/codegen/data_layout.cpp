#include "common/codegen/data_layout.h"

#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace isotrace::codegen {
namespace {

size_t round_up(size_t n, size_t to) {
  return (n + to - 1) / to * to;
}

// std140 rounds the alignment of records and array elements up to that of a vec4.
size_t std140_aggregate_align(size_t a) {
  return round_up(a, 16);
}

size_t field_offset_after(size_t end, const DataType& t, LayoutRule rule) {
  return round_up(end, align_of(t, rule));
}

// The distance between consecutive elements of an array of `element`.
size_t array_stride(const DataType& element, LayoutRule rule) {
  const size_t size = size_of(element, rule);
  if (rule == LayoutRule::std140)
    return round_up(size, std140_aggregate_align(align_of(element, rule)));
  return round_up(size, align_of(element, rule));
}

void put_scalar(std::vector<std::byte>& out, size_t at, DataType::Kind kind, double v) {
  if (kind == DataType::Kind::f64) {
    std::memcpy(out.data() + at, &v, 8);
    return;
  }
  std::byte bytes[4];
  if (kind == DataType::Kind::i32) {
    const std::int32_t i = static_cast<std::int32_t>(v);
    std::memcpy(bytes, &i, 4);
  } else {
    const float f = static_cast<float>(v);
    std::memcpy(bytes, &f, 4);
  }
  std::memcpy(out.data() + at, bytes, 4);
}

void pack_at(const DataType& type, const DataValue* value, LayoutRule rule,
             std::vector<std::byte>& out, size_t at) {
  using Kind = DataType::Kind;
  switch (type.kind) {
    case Kind::f32:
    case Kind::f64:
    case Kind::i32:
      put_scalar(out, at, type.kind, value ? value->number : 0.0);
      return;
    case Kind::vec3:
      for (int c = 0; c < 3; ++c)
        put_scalar(out, at + 4 * size_t(c), Kind::f32, value ? value->vec[c] : 0.0);
      return;
    case Kind::dvec3:
      for (int c = 0; c < 3; ++c)
        put_scalar(out, at + 8 * size_t(c), Kind::f64, value ? value->vec[c] : 0.0);
      return;
    case Kind::record: {
      if (value && value->parts.size() != type.fields.size())
        throw std::logic_error("a value of record " + type.name + " has " +
                               std::to_string(value->parts.size()) + " parts for " +
                               std::to_string(type.fields.size()) + " fields");
      size_t end = 0;
      for (size_t i = 0; i < type.fields.size(); ++i) {
        const DataType& ft = *type.fields[i].type;
        const size_t offset = field_offset_after(end, ft, rule);
        pack_at(ft, value ? &value->parts[i] : nullptr, rule, out, at + offset);
        end = offset + size_of(ft, rule);
      }
      return;
    }
    case Kind::array: {
      if (value && value->parts.size() > size_t(type.count))
        throw std::logic_error("an array value has more elements than its type holds");
      const size_t stride = array_stride(*type.element, rule);
      for (int i = 0; i < type.count; ++i) {
        const DataValue* v =
            value && size_t(i) < value->parts.size() ? &value->parts[size_t(i)] : nullptr;
        pack_at(*type.element, v, rule, out, at + size_t(i) * stride);
      }
      return;
    }
  }
}

void collect_leaves(const DataType& type, LayoutRule rule, const std::string& path, size_t at,
                    std::vector<LeafOffset>& out) {
  using Kind = DataType::Kind;
  switch (type.kind) {
    case Kind::f32:
    case Kind::f64:
    case Kind::i32:
    case Kind::vec3:
    case Kind::dvec3:
      out.push_back({path, type.kind, at});
      return;
    case Kind::record: {
      size_t end = 0;
      for (const DataField& f : type.fields) {
        const size_t offset = field_offset_after(end, *f.type, rule);
        collect_leaves(*f.type, rule, path.empty() ? f.name : path + "." + f.name, at + offset,
                       out);
        end = offset + size_of(*f.type, rule);
      }
      return;
    }
    case Kind::array: {
      const size_t stride = array_stride(*type.element, rule);
      for (int i = 0; i < type.count; ++i)
        collect_leaves(*type.element, rule, path + "[" + std::to_string(i) + "]",
                       at + size_t(i) * stride, out);
      return;
    }
  }
}

}  // namespace

namespace {

DataTypeRef leaf_type(DataType::Kind kind) {
  DataType t;
  t.kind = kind;
  return std::make_shared<DataType>(std::move(t));
}

}  // namespace

DataTypeRef f32_type() {
  static const DataTypeRef t = leaf_type(DataType::Kind::f32);
  return t;
}

DataTypeRef i32_type() {
  static const DataTypeRef t = leaf_type(DataType::Kind::i32);
  return t;
}

DataTypeRef vec3_type() {
  static const DataTypeRef t = leaf_type(DataType::Kind::vec3);
  return t;
}

DataTypeRef f64_type() {
  static const DataTypeRef t = leaf_type(DataType::Kind::f64);
  return t;
}

DataTypeRef dvec3_type() {
  static const DataTypeRef t = leaf_type(DataType::Kind::dvec3);
  return t;
}

DataTypeRef record_type(std::string name, std::vector<DataField> fields, bool core_record) {
  DataType t;
  t.kind = DataType::Kind::record;
  t.name = std::move(name);
  t.fields = std::move(fields);
  t.core_record = core_record;
  return std::make_shared<DataType>(std::move(t));
}

DataTypeRef array_type(DataTypeRef element, int count) {
  DataType t;
  t.kind = DataType::Kind::array;
  t.element = std::move(element);
  t.count = count;
  return std::make_shared<DataType>(std::move(t));
}

DataValue number_value(double v) {
  DataValue d;
  d.number = v;
  return d;
}

DataValue vec3_value(double x, double y, double z) {
  DataValue d;
  d.vec = {x, y, z};
  return d;
}

DataValue parts_value(std::vector<DataValue> parts) {
  DataValue d;
  d.parts = std::move(parts);
  return d;
}

size_t align_of(const DataType& type, LayoutRule rule) {
  using Kind = DataType::Kind;
  switch (type.kind) {
    case Kind::f32:
    case Kind::i32:
      return 4;
    case Kind::vec3:
      return rule == LayoutRule::std140 ? 16 : 4;
    case Kind::f64:
      return 8;
    case Kind::dvec3:
      return rule == LayoutRule::std140 ? 32 : 8;
    case Kind::record: {
      size_t a = 1;
      for (const DataField& f : type.fields) a = std::max(a, align_of(*f.type, rule));
      return rule == LayoutRule::std140 ? std140_aggregate_align(a) : a;
    }
    case Kind::array: {
      const size_t a = align_of(*type.element, rule);
      return rule == LayoutRule::std140 ? std140_aggregate_align(a) : a;
    }
  }
  return 4;
}

size_t size_of(const DataType& type, LayoutRule rule) {
  using Kind = DataType::Kind;
  switch (type.kind) {
    case Kind::f32:
    case Kind::i32:
      return 4;
    case Kind::vec3:
      return 12;
    case Kind::f64:
      return 8;
    case Kind::dvec3:
      return 24;
    case Kind::record: {
      size_t end = 0;
      for (const DataField& f : type.fields)
        end = field_offset_after(end, *f.type, rule) + size_of(*f.type, rule);
      return round_up(end, align_of(type, rule));
    }
    case Kind::array:
      return size_t(type.count) * array_stride(*type.element, rule);
  }
  return 0;
}

std::vector<LeafOffset> leaf_offsets(const DataType& type, LayoutRule rule) {
  std::vector<LeafOffset> out;
  collect_leaves(type, rule, "", 0, out);
  return out;
}

namespace {

bool is_vector(DataType::Kind k) {
  return k == DataType::Kind::vec3 || k == DataType::Kind::dvec3;
}

// The kind of the last leaf of `type`, in declaration order.
DataType::Kind last_leaf_kind(const DataType& type) {
  if (type.kind == DataType::Kind::record)
    return type.fields.empty() ? DataType::Kind::record : last_leaf_kind(*type.fields.back().type);
  if (type.kind == DataType::Kind::array) return last_leaf_kind(*type.element);
  return type.kind;
}

// `last`: nothing of the enclosing type follows `type`.
bool tail_followed(const DataType& type, bool last) {
  if (type.kind == DataType::Kind::record) {
    for (size_t i = 0; i < type.fields.size(); ++i)
      if (tail_followed(*type.fields[i].type, last && i + 1 == type.fields.size())) return true;
    return false;
  }
  if (type.kind != DataType::Kind::array) return false;
  const DataType& e = *type.element;
  if (e.kind == DataType::Kind::record && is_vector(last_leaf_kind(e)) && !last) return true;
  return tail_followed(e, false);  // an element is followed by the next
}

}  // namespace

bool vector_tail_followed(const DataType& type) {
  return tail_followed(type, true);
}

void pack(const DataType& type, const DataValue& value, LayoutRule rule,
          std::vector<std::byte>& out) {
  const size_t at = round_up(out.size(), align_of(type, rule));
  out.resize(at + size_of(type, rule), std::byte{0});
  pack_at(type, &value, rule, out, at);
}

}  // namespace isotrace::codegen
