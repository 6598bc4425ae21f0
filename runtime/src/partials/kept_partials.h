// A slave's kept partial sums (reduce fields too big to send back per chunk) and the master's
// orders to combine them (ReductionTree): merges into a partial are applied in the order the
// master numbered them, whatever order the contributions arrive in from other slaves, and a
// partial leaves (to another slave, or back to the master) only once every merge announced
// into it is applied.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "mssp/buffer.h"
#include "mssp/program.h"

namespace mssp {

// into + from as one encoded partial of `field`, added in `scratch` (a state object of the
// program's kind that nothing else uses: the caller's own copy of the field stays as it was).
Buffer add_partials(const FieldInfo& field, void* scratch, Buffer& into, Buffer& from);
// The same, the sum written over `into` (its storage reused: a slave merges a partial per
// leaf of a sized loop, up to 1024 a loop).
void add_partials_into(const FieldInfo& field, void* scratch, Buffer& into, Buffer& from);

class KeptPartials {
 public:
  // into + from as one encoded partial of `field`.
  using Add = std::function<Buffer(int field, Buffer& into, Buffer& from)>;
  // A partial ready to travel: to `to_rank` as merge `step` into its run `into`, or, with
  // to_rank < 0, back to the master as the whole sum of run `into`.
  struct Outgoing {
    int to_rank;
    int field;
    std::int64_t into;
    int step;
    Buffer bytes;
  };

  explicit KeptPartials(Add add) : add_(std::move(add)) {}

  void keep(int field, std::int64_t run, Buffer bytes);
  // The master's orders. Merge `step` into (field, into) comes from (field, from) on this slave
  // when `from_here`, else from another slave (contribution()).
  std::vector<Outgoing> merge(int field, std::int64_t into, int step, std::int64_t from, bool from_here);
  std::vector<Outgoing> send(int field, std::int64_t run, int to_rank, std::int64_t into, int step);
  std::vector<Outgoing> give_back(int field, std::int64_t run);
  void drop(std::int64_t run);  // a squashed run's partials
  void clear() { partials_.clear(); }  // the program function's run was lost (master/recovery.h)
  // A partial from another slave: merge `step` into (field, into).
  std::vector<Outgoing> contribution(int field, std::int64_t into, int step, Buffer bytes);

  std::size_t size() const { return partials_.size(); }

 private:
  using Key = std::pair<int, std::int64_t>;  // field, run
  // What to do with a partial once complete: travel (Outgoing), or merge into a partial here.
  struct Departure {
    bool local = false;
    Outgoing out;
  };
  struct Partial {
    Buffer bytes;
    int announced = 0;  // merges into it the master ordered
    int applied = 0;
    std::map<int, Buffer> early;  // contributions that came before their turn, by step
    std::optional<Departure> departure;  // ordered by the master; it leaves once complete
  };
  Partial& at(int field, std::int64_t run);
  void apply(int field, std::int64_t into, int step, Buffer bytes, std::vector<Outgoing>& out);
  void depart_if_complete(int field, std::int64_t run, std::vector<Outgoing>& out);
  void order(int field, std::int64_t run, Departure departure, std::vector<Outgoing>& out);

  Add add_;
  std::map<Key, Partial> partials_;
};

}  // namespace mssp
