// --dump-blocks: the analysis as JSON (llvm::json), for people and for tests. Keys are stable;
// lists are in source order (fields in declaration order, blocks in program order).
#include "msspc/Translator.h"

#include "llvm/Support/ErrorHandling.h"
#include "llvm/Support/JSON.h"
#include "llvm/Support/raw_ostream.h"

namespace msspc {
namespace {

const char* writeName(WriteAccess write) {
  switch (write) {
    case WriteAccess::None: return "none";
    case WriteAccess::Whole: return "whole";
    case WriteAccess::Partitioned: return "partitioned";
    case WriteAccess::Reduce: return "reduce";
  }
  llvm_unreachable("a write access without a name");
}

std::string place(const SourcePlace& where) {
  return where.file + ":" + std::to_string(where.line) + ":" + std::to_string(where.column);
}

void fieldNames(llvm::json::OStream& json, const ProgramModel& model, const std::vector<int>& fields) {
  json.array([&] {
    for (int field : fields) json.value(model.state.fields[field].name);
  });
}

void access(llvm::json::OStream& json, const ProgramModel& model, const FieldAccess& a) {
  json.object([&] {
    json.attribute("field", model.state.fields[a.field].name);
    json.attribute("read", a.read_whole ? "whole" : a.read_partitioned ? "partitioned" : "none");
    if (!a.read_whole && !a.issue_offsets.empty())
      json.attributeArray("offsets_at_issue", [&] {
        for (const std::string& offset : a.issue_offsets) json.value(offset);
      });
    else if (!a.read_whole && a.read_partitioned)
      json.attributeArray("offsets", [&] {
        json.value(a.offset_min);
        json.value(a.offset_max);
      });
    if (!a.read_whole && !a.wrap_offsets.empty())
      json.attributeArray("wrap_offsets", [&] {
        for (const std::string& offset : a.wrap_offsets) json.value(offset);
      });
    if (!a.row_length_at_issue.empty()) json.attribute("row_length_at_issue", a.row_length_at_issue);
    else if (a.row_length != 1) json.attribute("row_length", a.row_length);
    json.attribute("write", writeName(a.write));
  });
}

/// Block `consumer` depends on block `producer` through the fields one writes and the other
/// reads (in either program order: inside loops, later instances read earlier writes).
std::vector<int> sharedFields(const BlockModel& producer, const BlockModel& consumer) {
  std::vector<int> fields;
  for (const FieldAccess& write : producer.accesses) {
    if (write.write == WriteAccess::None) continue;
    for (const FieldAccess& read : consumer.accesses)
      if (read.field == write.field && (read.reads() || read.write == WriteAccess::Reduce)) fields.push_back(read.field);
  }
  return fields;
}

void state(llvm::json::OStream& json, const ProgramModel& model) {
  json.attributeObject("state", [&] {
    json.attribute("type", model.state.type);
    json.attribute("at", place(model.state.place));
    json.attributeArray("fields", [&] {
      for (size_t i = 0; i < model.state.fields.size(); ++i) {
        const StateField& field = model.state.fields[i];
        json.object([&] {
          json.attribute("id", static_cast<int64_t>(i));
          json.attribute("name", field.name);
          json.attribute("type", field.type);
          json.attribute("shape", mssp::spelling(field.shape));
          json.attribute("speculable", field.arithmetic_scalar);
          json.attribute("reducible", field.reducible);
          if (field.scratch) json.attribute("scratch", true);
        });
      }
    });
  });
}

void program(llvm::json::OStream& json, const ProgramModel& model) {
  json.attributeObject("program", [&] {
    json.attribute("function", model.program_function);
    json.attribute("at", place(model.program_place));
    json.attributeArray("locals", [&] {
      for (const FrameVariable& local : model.frame)
        json.object([&] {
          json.attribute("name", local.name);
          json.attribute("type", local.type);
        });
    });
    json.attribute("pc_states", static_cast<int64_t>(model.machine.size()));
  });
}

void block(llvm::json::OStream& json, const ProgramModel& model, const BlockModel& block) {
  json.object([&] {
    json.attribute("id", block.id);
    json.attribute("name", block.name);
    json.attribute("kind", mssp::spelling(block.kind));
    json.attribute("at", place(block.place));
    if (block.kind == BlockKind::ParallelFor) {
      json.attribute("induction", block.induction_variable);
      if (block.chunk > 0) json.attribute("chunk", block.chunk);
      else json.attribute("chunk", "auto");
    }
    json.attributeArray("accesses", [&] {
      for (const FieldAccess& a : block.accesses) access(json, model, a);
    });
    json.attributeArray("locals", [&] {
      for (int local : block.locals) json.value(model.frame[local].name);
    });
    json.attributeArray("speculate", [&] {
      for (const Speculation& speculation : block.speculate)
        json.object([&] {
          json.attribute("field", model.state.fields[speculation.field].name);
          json.attribute("predictor", mssp::spelling(speculation.predictor));
          if (!speculation.never_fires.empty()) json.attribute("never_fires", speculation.never_fires);
        });
    });
    json.attributeArray("depends_on", [&] {
      for (const BlockModel& producer : model.blocks) {
        std::vector<int> fields = sharedFields(producer, block);
        if (fields.empty()) continue;
        json.object([&] {
          json.attribute("block", producer.name);
          json.attributeBegin("fields");
          fieldNames(json, model, fields);
          json.attributeEnd();
        });
      }
    });
  });
}

}  // namespace

std::string dumpBlocks(const ProgramModel& model) {
  std::string text;
  llvm::raw_string_ostream out(text);
  llvm::json::OStream json(out, /*IndentSize=*/2);
  json.object([&] {
    json.attribute("file", model.source_file);
    state(json, model);
    program(json, model);
    json.attributeArray("blocks", [&] {
      for (const BlockModel& b : model.blocks) block(json, model, b);
    });
    json.attributeArray("branches", [&] {
      for (const BranchSite& site : model.branches)
        json.object([&] {
          json.attribute("site", site.site);
          json.attribute("statement", site.statement);
          json.attribute("at", place(site.place));
          json.attributeBegin("reads");
          fieldNames(json, model, site.fields);
          json.attributeEnd();
          json.attribute("predicted", site.predicted);
        });
    });
    // Swaps of two vector fields the master does by renaming them (Master::swap).
    json.attributeArray("swaps", [&] {
      for (const PcState& pc : model.machine)
        for (const MasterOp& op : pc.ops)
          if (op.kind == MasterOp::Swap)
            json.object([&] {
              json.attributeBegin("fields");
              fieldNames(json, model, op.fields);
              json.attributeEnd();
              json.attribute("at", place(op.place));
            });
    });
    json.attributeArray("cached", [&] {
      for (const CachedFunction& cached : model.cached)
        json.object([&] {
          json.attribute("function", cached.name);
          json.attributeBegin("fields");
          fieldNames(json, model, cached.fields);
          json.attributeEnd();
        });
    });
  });
  out << "\n";
  out.flush();
  return text;
}

}  // namespace msspc
