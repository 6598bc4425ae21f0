#include "wire/protocol.h"

#include <algorithm>

#include "mssp/huge_pages.h"

namespace mssp {

void load_checked_range(const FieldInfo& field, void* state, std::int64_t lo, std::int64_t hi, Buffer& data) {
  const std::int64_t size = field.size(state);
  if (lo < 0 || lo > hi || hi > size)
    throw ProtocolError("elements [" + std::to_string(lo) + ", " + std::to_string(hi) + ") of field '" + field.name +
                        "', which has " + std::to_string(size));
  field.load_range(state, lo, hi, data);
}

void resize_checked(const FieldInfo& field, void* state, std::int64_t length, std::uint64_t memory_bytes) {
  if (length < 0) throw ProtocolError("negative length for field '" + std::string(field.name) + "'");
  if (static_cast<std::uint64_t>(length) > memory_bytes / std::max<std::size_t>(1, field.element_bytes))
    throw ProtocolError("length " + std::to_string(length) + " for field '" + field.name + "': " +
                        std::to_string(field.element_bytes) + " bytes an element, more than the node's " +
                        std::to_string(memory_bytes) + " bytes of memory");
  field.resize(state, length);
}

void put_bytes(Buffer& b, const Buffer& bytes) {
  b.put<std::uint64_t>(bytes.size());
  b.write(bytes.data(), bytes.size());
}

Buffer get_bytes(Buffer& b) {
  const auto size = b.get<std::uint64_t>();
  if (size > b.remaining())
    throw ProtocolError("byte string of " + std::to_string(size) + " bytes exceeds the message");
  std::vector<std::uint8_t> bytes;
  resize_on_huge_pages(bytes, size);
  b.read(bytes.data(), size);
  return Buffer(std::move(bytes));
}

void put_string(Buffer& b, const std::string& s) {
  b.put<std::uint64_t>(s.size());
  b.write(s.data(), s.size());
}

std::string get_string(Buffer& b) {
  Buffer bytes = get_bytes(b);
  return std::string(bytes.bytes().begin(), bytes.bytes().end());
}

std::uint64_t fingerprint(const Program& program) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* data, std::size_t size) {
    for (std::size_t i = 0; i < size; ++i) h = (h ^ static_cast<const std::uint8_t*>(data)[i]) * 1099511628211ull;
  };
  auto mix_string = [&mix](const char* s) { mix(s, std::char_traits<char>::length(s) + 1); };
  mix_string(program.name);
  for (const FieldInfo& f : program.fields) {
    mix_string(f.name);
    mix(&f.shape, sizeof f.shape);
    mix(&f.scalar_bytes, sizeof f.scalar_bytes);
    mix(&f.residence, sizeof f.residence);
  }
  for (const BlockInfo& b : program.blocks) {
    mix_string(b.name);
    mix(&b.kind, sizeof b.kind);
    mix(&b.chunk, sizeof b.chunk);
    for (const Access& a : b.accesses) {
      mix(&a.field, sizeof a.field);
      mix(&a.mode, sizeof a.mode);
      mix(&a.extent, sizeof a.extent);
      mix(&a.first_offset, sizeof a.first_offset);
      mix(&a.last_offset, sizeof a.last_offset);
      mix(&a.row_length, sizeof a.row_length);
    }
  }
  for (const auto& [first, second] : program.swapped_fields) {
    mix(&first, sizeof first);
    mix(&second, sizeof second);
  }
  return h;
}

const FieldInfo& field_at(const Program& program, std::int64_t id) {
  if (id < 0 || id >= static_cast<std::int64_t>(program.fields.size()))
    throw ProtocolError("field id " + std::to_string(id) + " out of range (the program has " +
                        std::to_string(program.fields.size()) + " fields)");
  return program.fields[id];
}

const BlockInfo& block_at(const Program& program, std::int64_t id) {
  if (id < 0 || id >= static_cast<std::int64_t>(program.blocks.size()))
    throw ProtocolError("block id " + std::to_string(id) + " out of range (the program has " +
                        std::to_string(program.blocks.size()) + " blocks)");
  return program.blocks[id];
}

ElementRange access_range(const Access& access, std::int64_t lo, std::int64_t hi,
                          std::int64_t size) {
  if (access.extent == Extent::Whole || access.mode == Mode::Reduce) return {0, size};
  const std::int64_t first = std::clamp<std::int64_t>(lo * access.row_length + access.first_offset, 0, size);
  const std::int64_t last = std::clamp<std::int64_t>(hi * access.row_length + access.last_offset, 0, size);
  return {first, std::max(first, last)};
}

Buffer encode_halos(const std::vector<Access>& issued) {
  Buffer halos;
  for (const Access& a : issued)
    if (a.offsets_at_issue) halos.put(Halo{a.first_offset, a.last_offset, a.row_length});
  return halos;
}

std::vector<Access> decode_halos(const std::vector<Access>& declared, Buffer& halos) {
  std::vector<Access> issued = declared;
  for (Access& a : issued) {
    if (!a.offsets_at_issue) continue;
    set_halo(a, halos.get<Halo>());
    if (a.row_length < 0) throw ProtocolError("a run's halo has a negative row length");
  }
  if (halos.remaining() != 0) throw ProtocolError("a run carries more halos than its block's accesses take");
  return issued;
}

std::vector<bool> fields_read_whole(const Program& program) {
  std::vector<bool> whole(program.fields.size(), false);
  for (const BlockInfo& block : program.blocks)
    for (const Access& a : block.accesses)
      if (a.mode == Mode::Read && a.extent == Extent::Whole && a.field >= 0 &&
          a.field < static_cast<int>(whole.size()))
        whole[a.field] = true;
  // A field's name may stand for the other's rows after a swap: read whole if either is.
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& [first, second] : program.swapped_fields) {
      if (first < 0 || second < 0 || first >= static_cast<int>(whole.size()) || second >= static_cast<int>(whole.size()))
        continue;
      if (whole[first] == whole[second]) continue;
      whole[first] = whole[second] = true;
      changed = true;
    }
  }
  return whole;
}

}  // namespace mssp
