#include "partials/kept_partials.h"

#include <string>

namespace mssp {

namespace {
void sum_in_scratch(const FieldInfo& field, void* scratch, Buffer& into, Buffer& from) {
  if (!field.add) throw ProtocolError(std::string("merge of field '") + field.name + "', which is not reducible");
  field.load(scratch, into);
  field.add(scratch, from);
}
}  // namespace

Buffer add_partials(const FieldInfo& field, void* scratch, Buffer& into, Buffer& from) {
  sum_in_scratch(field, scratch, into, from);
  Buffer sum;
  field.save(scratch, sum);
  return sum;
}

void add_partials_into(const FieldInfo& field, void* scratch, Buffer& into, Buffer& from) {
  sum_in_scratch(field, scratch, into, from);
  into.clear();
  field.save(scratch, into);
}

KeptPartials::Partial& KeptPartials::at(int field, std::int64_t run) {
  const auto it = partials_.find({field, run});
  if (it == partials_.end())
    throw ProtocolError("no kept partial of field " + std::to_string(field) + " for run " + std::to_string(run));
  return it->second;
}

void KeptPartials::keep(int field, std::int64_t run, Buffer bytes) {
  Partial& p = partials_[{field, run}];
  p.bytes = std::move(bytes);
}

void KeptPartials::apply(int field, std::int64_t into, int step, Buffer bytes, std::vector<Outgoing>& out) {
  Partial& p = at(field, into);
  if (step < p.applied || p.early.count(step)) throw ProtocolError("merge step " + std::to_string(step) + " twice");
  p.early.emplace(step, std::move(bytes));
  for (auto next = p.early.find(p.applied); next != p.early.end(); next = p.early.find(p.applied)) {
    p.bytes.rewind();
    next->second.rewind();
    p.bytes = add_(field, p.bytes, next->second);
    p.early.erase(next);
    ++p.applied;
  }
  depart_if_complete(field, into, out);
}

void KeptPartials::depart_if_complete(int field, std::int64_t run, std::vector<Outgoing>& out) {
  const auto it = partials_.find({field, run});
  if (it == partials_.end()) return;
  Partial& p = it->second;
  if (p.applied != p.announced || !p.departure) return;
  Departure d = std::move(*p.departure);
  d.out.bytes = std::move(p.bytes);
  partials_.erase(it);
  if (d.local) {
    apply(d.out.field, d.out.into, d.out.step, std::move(d.out.bytes), out);
  } else {
    out.push_back(std::move(d.out));
  }
}

void KeptPartials::order(int field, std::int64_t run, Departure departure, std::vector<Outgoing>& out) {
  Partial& p = at(field, run);
  if (p.departure) throw ProtocolError("a kept partial ordered to leave twice");
  p.departure = std::move(departure);
  depart_if_complete(field, run, out);
}

std::vector<KeptPartials::Outgoing> KeptPartials::merge(int field, std::int64_t into, int step, std::int64_t from,
                                                        bool from_here) {
  std::vector<Outgoing> out;
  Partial& p = at(field, into);
  if (step != p.announced) throw ProtocolError("merge step " + std::to_string(step) + " out of order");
  ++p.announced;
  if (from_here) order(field, from, {true, {-1, field, into, step, Buffer()}}, out);
  return out;
}

std::vector<KeptPartials::Outgoing> KeptPartials::send(int field, std::int64_t run, int to_rank, std::int64_t into,
                                                       int step) {
  std::vector<Outgoing> out;
  order(field, run, {false, {to_rank, field, into, step, Buffer()}}, out);
  return out;
}

std::vector<KeptPartials::Outgoing> KeptPartials::give_back(int field, std::int64_t run) {
  std::vector<Outgoing> out;
  order(field, run, {false, {-1, field, run, 0, Buffer()}}, out);
  return out;
}

void KeptPartials::drop(std::int64_t run) {
  for (auto it = partials_.begin(); it != partials_.end();)
    it = it->first.second == run ? partials_.erase(it) : std::next(it);
}

std::vector<KeptPartials::Outgoing> KeptPartials::contribution(int field, std::int64_t into, int step, Buffer bytes) {
  std::vector<Outgoing> out;
  apply(field, into, step, std::move(bytes), out);
  return out;
}

}  // namespace mssp
