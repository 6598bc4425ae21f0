// The translator's view of an annotated program, free of Clang types: the analysis fills it
// in from the AST, the emitters and --dump-blocks read it. Everything that depends on the
// source text (expression texts, block bodies, edits of the original file) is already
// resolved into strings here, so the emitters are plain string code.
#pragma once

#include "mssp/vocabulary.h"

#include <cstdint>
#include <string>
#include <vector>

namespace msspc {

/// A place in the source, with the file path relative to the source root.
struct SourcePlace {
  std::string file;
  unsigned line = 0;
  unsigned column = 0;
  std::string str() const { return file + ":" + std::to_string(line); }
};

// The words the runtime shares (runtime/include/mssp/vocabulary.h): how the runtime moves a
// field, how a reduce() field's partials combine, what a block directive made, how a
// speculate() input is predicted.
using mssp::BlockKind;
using mssp::FieldShape;
using mssp::Predictor;
using mssp::ReduceOp;

struct StateField {
  std::string name;
  std::string type;           // as written in the state struct, for readers of the dump
  FieldShape shape = FieldShape::Whole;
  bool arithmetic_scalar = false;  // may be named in speculate()
  bool reducible = false;          // arithmetic scalar, array or vector of arithmetic
  ReduceOp reduce_op = ReduceOp::Sum;  // how the blocks that reduce it combine partials (one for all)
  bool scratch = false;  // named in `program scratch(...)`: its rows stay on the slaves that wrote them
};

/// A struct reachable from the state that holds vectors: msspc generates its codec.
struct NestedCodec {
  std::string type;                  // fully qualified type name
  std::vector<std::string> members;  // member names, in declaration order
};

struct StateModel {
  std::string type;  // fully qualified name of the state struct
  SourcePlace place;
  std::vector<StateField> fields;
  std::vector<NestedCodec> codecs;  // in dependency order (members before users)
};

enum class WriteAccess { None, Whole, Partitioned, Reduce };

/// What one block does to one state field.
struct FieldAccess {
  int field = -1;
  bool read_whole = false;
  bool read_partitioned = false;  // f[i + c] with c in [offset_min, offset_max]
  int64_t offset_min = 0;
  int64_t offset_max = 0;
  // Set when some c is loop-invariant but not a constant (f[i - n]): every offset c, constant
  // or not, as the master's step function computes it at issue; offset_min/max do not apply.
  std::vector<std::string> issue_offsets;
  // Neighbours on a torus (`((i + 1) % n) * n + j` over a flat k, i = k / n, j = k % n): each
  // offset, computed at issue, is a read f[i + c] of its own, so a wrap to the far side of the
  // grid reads that side's row, not everything between.
  std::vector<std::string> wrap_offsets;
  // Rows of a flat array, f[i * n + c + j] with 0 <= j < n (for f[i + c], 1): iteration i touches
  // the elements [i * n + c, (i + 1) * n + c), c the offsets above. A constant, or, when n is
  // loop-invariant but not constant, as the master computes it at issue (row_length_at_issue;
  // then the offsets are all in issue_offsets, and the write's range is computed at issue too).
  int64_t row_length = 1;
  std::string row_length_at_issue;
  WriteAccess write = WriteAccess::None;
  bool reads() const { return read_whole || read_partitioned; }
};

struct Speculation {
  int field = -1;
  Predictor predictor = Predictor::Last;
  // Why the field is always committed when the master issues the block, so the prediction can
  // never be used (it waits for the field just before, or issues the block first thing); empty
  // when it may fire.
  std::string never_fires;
};

/// Two vector fields of one type the program swaps (`std::swap(s.a, s.b)`): the runtime renames
/// them on every process, no element moves (Master::swap).
struct FieldSwap {
  int first = -1;
  int second = -1;
  SourcePlace place;  // the swap statement
};

/// A variable of the program function as the master keeps it (a member of the Frame).
struct FrameVariable {
  std::string name;        // name in the source
  std::string frame_name;  // member of Frame (differs when two scopes reuse a name)
  std::string type;        // unqualified type spelling
  SourcePlace place;       // its declaration
};

struct BlockModel {
  int id = 0;
  std::string name;
  BlockKind kind = BlockKind::Block;
  SourcePlace place;
  int64_t chunk = 0;  // iterations per instance; 0 lets the runtime choose
  std::vector<FieldAccess> accesses;  // sorted by field
  std::vector<Speculation> speculate;
  std::vector<int> locals;  // indices into ProgramModel::frame, the locals the block reads
  std::vector<int> offset_fields;  // state fields the issue_offsets read: the master waits for them
  std::string induction_variable;  // parallel_for only
  std::string induction_type;
  std::string body;  // the original text of the block body (the loop body for loops)
  SourcePlace body_place;
  unsigned body_indent = 0;  // leading spaces of the source line where the body begins
  bool uses_state = false;  // the body names the state parameter
  bool continues = false;   // a loop body with `continue`: it ends the iteration
  // Swaps among the body's statements whose fields nothing else in the block names: the
  // master renames the fields once the block is issued, and their statements are blanked
  // out of `body`.
  std::vector<FieldSwap> swaps;
};

/// One step of the master's state machine. A pc state holds plain code and at most one
/// event (WaitFor, Issue, Swap, Branch), and ends with a transfer (Jump, Branch, Test, Done).
struct MasterOp {
  enum Kind { Assign, WaitFor, Issue, Swap, Jump, Branch, Test, Done } kind = Jump;
  SourcePlace place;
  std::string text;         // Assign: a statement over the frame; Branch, Test: the condition
  std::vector<int> fields;  // WaitFor, Branch: state fields the master reads; Swap: the two fields
  int block = -1;           // Issue
  std::string lo, hi;       // Issue of a parallel_for: iteration range, over the frame
  int target = -1;          // Jump: next pc; Branch, Test: pc when true
  int otherwise = -1;       // Branch, Test: pc when false
  int site = -1;            // Branch: site id, an index into ProgramModel::branches
  std::string statement;    // Branch, Test: the statement whose condition it is (while, for, do, if)
  // What its expressions name, so that the generated code binds only what it uses.
  bool names_state = false;   // Assign, Test, Issue (bounds, halos): the program function's parameter
  bool names_locals = false;  // Branch: a local of the program function (its condition reads the frame)
  bool isEvent() const { return kind == WaitFor || kind == Issue || kind == Swap || kind == Branch; }
  bool isTransfer() const { return kind == Jump || kind == Branch || kind == Test || kind == Done; }
};

struct PcState {
  int pc = 0;
  std::vector<MasterOp> ops;
};

struct BranchSite {
  int site = 0;
  SourcePlace place;
  std::string statement;    // while, for, do, if
  std::vector<int> fields;  // state fields the condition reads
  bool predicted = false;   // some block writes one of them: the BTB predicts it
};

struct CachedFunction {
  std::string name;  // the user's function; its definition is renamed to name + "_mssp_build"
  std::string signature;  // return type, name and parameter list of the wrapper
  std::string parameter;  // the wrapper's parameter name
  std::vector<int> fields;  // the fields whose versions key the cache
  SourcePlace place;
  unsigned insert_offset = 0;  // end of the user's definition: the wrapper goes there
};

/// A range of the annotated file, by byte offsets.
struct TextRange {
  unsigned offset = 0;
  unsigned length = 0;
  bool valid = false;
};

/// A text edit of the annotated file: replace the range by `text`.
struct TextEdit {
  TextRange range;
  std::string text;
};

struct ProgramModel {
  std::string source_file;  // relative to the source root
  std::string stem;
  std::string source_text;  // the annotated file, as read
  std::vector<std::string> input_files;  // the annotated file, then every file it included (absolute)
  StateModel state;
  std::string program_function;  // its name
  std::string state_parameter;   // its parameter's name
  SourcePlace program_place;
  std::vector<FrameVariable> frame;
  std::vector<BlockModel> blocks;
  std::vector<BranchSite> branches;
  std::vector<PcState> machine;  // pc 0 is the entry
  std::vector<CachedFunction> cached;
  std::string state_type_spelling;  // the state type as the program function spells it
  std::vector<std::string> program_namespaces;  // enclosing namespaces, outermost first
  unsigned generated_offset = 0;  // where the generated code goes: before the program function
  TextRange program_body;  // replaced: master, by the call into the runtime; slave, by a throw
  TextRange main_name;     // master: renamed, the runtime's main calls it
  bool main_takes_arguments = false;
  std::vector<TextRange> slave_removed;  // main, and file-local functions only main used
  std::vector<TextEdit> common_edits;    // both: pragmas commented out, cached builders renamed
  std::vector<TextEdit> master_edits;    // master: `return 0;` where the renamed main ends without one
};

}  // namespace msspc
