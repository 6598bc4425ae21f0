// --dump-blocks: the analysis as JSON, for people and for tests. Keys are stable; lists
// are in source order (fields in declaration order, blocks in program order).
#include "msspc/Translator.h"

#include <cstdio>
#include <set>

namespace msspc {
namespace {

class JsonWriter {
 public:
  std::string text;

  static std::string quote(const std::string& value) {
    std::string out = "\"";
    for (char c : value) {
      switch (c) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\t': out += "\\t"; break;
        default:
          if (static_cast<unsigned char>(c) < 0x20) {
            char escaped[8];
            std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
            out += escaped;
          } else {
            out += c;
          }
      }
    }
    return out + "\"";
  }
};

const char* shapeName(FieldShape shape) {
  switch (shape) {
    case FieldShape::Whole: return "whole";
    case FieldShape::Elements: return "elements";
    case FieldShape::Rows: return "rows";
  }
  return "whole";
}

const char* writeName(WriteAccess write) {
  switch (write) {
    case WriteAccess::None: return "none";
    case WriteAccess::Whole: return "whole";
    case WriteAccess::Partitioned: return "partitioned";
    case WriteAccess::Reduce: return "reduce";
  }
  return "none";
}

std::string place(const SourcePlace& where) {
  return JsonWriter::quote(where.file + ":" + std::to_string(where.line) + ":" + std::to_string(where.column));
}

std::string fieldNames(const ProgramModel& model, const std::vector<int>& fields) {
  std::string out = "[";
  for (size_t i = 0; i < fields.size(); ++i)
    out += (i ? ", " : "") + JsonWriter::quote(model.state.fields[fields[i]].name);
  return out + "]";
}

std::string access(const ProgramModel& model, const FieldAccess& a) {
  std::string read = a.read_whole ? "\"whole\"" : a.read_partitioned ? "\"partitioned\"" : "\"none\"";
  std::string out = "{\"field\": " + JsonWriter::quote(model.state.fields[a.field].name) + ", \"read\": " + read;
  if (!a.read_whole && !a.issue_offsets.empty()) {
    std::string offsets;
    for (const std::string& offset : a.issue_offsets) offsets += (offsets.empty() ? "" : ", ") + JsonWriter::quote(offset);
    out += ", \"offsets_at_issue\": [" + offsets + "]";
  } else if (!a.read_whole && a.read_partitioned) {
    out += ", \"offsets\": [" + std::to_string(a.offset_min) + ", " + std::to_string(a.offset_max) + "]";
  }
  if (!a.row_length_at_issue.empty()) out += ", \"row_length_at_issue\": " + JsonWriter::quote(a.row_length_at_issue);
  else if (a.row_length != 1) out += ", \"row_length\": " + std::to_string(a.row_length);
  return out + ", \"write\": \"" + writeName(a.write) + "\"}";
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

}  // namespace

std::string dumpBlocks(const ProgramModel& model) {
  std::string out = "{\n  \"file\": " + JsonWriter::quote(model.source_file) + ",\n";
  out += "  \"state\": {\"type\": " + JsonWriter::quote(model.state.type) + ", \"at\": " + place(model.state.place) +
         ", \"fields\": [\n";
  for (size_t i = 0; i < model.state.fields.size(); ++i) {
    const StateField& field = model.state.fields[i];
    out += "    {\"id\": " + std::to_string(i) + ", \"name\": " + JsonWriter::quote(field.name) +
           ", \"type\": " + JsonWriter::quote(field.type) + ", \"shape\": \"" + shapeName(field.shape) +
           "\", \"speculable\": " + (field.arithmetic_scalar ? "true" : "false") +
           ", \"reducible\": " + (field.reducible ? "true" : "false") + (field.scratch ? ", \"scratch\": true" : "") +
           "}" +
           (i + 1 < model.state.fields.size() ? ",\n" : "\n");
  }
  out += "  ]},\n  \"program\": {\"function\": " + JsonWriter::quote(model.program_function) + ", \"at\": " +
         place(model.program_place) + ", \"locals\": [";
  for (size_t i = 0; i < model.frame.size(); ++i)
    out += (i ? ", " : "") + std::string("{\"name\": ") + JsonWriter::quote(model.frame[i].name) +
           ", \"type\": " + JsonWriter::quote(model.frame[i].type) + "}";
  out += "], \"pc_states\": " + std::to_string(model.machine.size()) + "},\n  \"blocks\": [\n";
  for (size_t b = 0; b < model.blocks.size(); ++b) {
    const BlockModel& block = model.blocks[b];
    out += "    {\"id\": " + std::to_string(block.id) + ", \"name\": " + JsonWriter::quote(block.name) +
           ", \"kind\": \"" + blockKindSpelling(block.kind) + "\", \"at\": " + place(block.place);
    if (block.kind == BlockKind::ParallelFor)
      out += ", \"induction\": " + JsonWriter::quote(block.induction_variable) + ", \"chunk\": " +
             (block.chunk > 0 ? std::to_string(block.chunk) : std::string("\"auto\""));
    out += ",\n     \"accesses\": [";
    for (size_t a = 0; a < block.accesses.size(); ++a)
      out += std::string(a ? ",\n                  " : "") + access(model, block.accesses[a]);
    out += "],\n     \"locals\": [";
    for (size_t l = 0; l < block.locals.size(); ++l)
      out += (l ? ", " : "") + JsonWriter::quote(model.frame[block.locals[l]].name);
    out += "],\n     \"speculate\": [";
    for (size_t s = 0; s < block.speculate.size(); ++s)
      out += std::string(s ? ", " : "") + "{\"field\": " +
             JsonWriter::quote(model.state.fields[block.speculate[s].field].name) + ", \"predictor\": \"" +
             predictorSpelling(block.speculate[s].predictor) + "\"" +
             (block.speculate[s].never_fires.empty() ? "" : ", \"never_fires\": " + JsonWriter::quote(block.speculate[s].never_fires)) +
             "}";
    out += "],\n     \"depends_on\": [";
    bool first = true;
    for (const BlockModel& producer : model.blocks) {
      std::vector<int> fields = sharedFields(producer, block);
      if (fields.empty()) continue;
      out += std::string(first ? "" : ", ") + "{\"block\": " + JsonWriter::quote(producer.name) +
             ", \"fields\": " + fieldNames(model, fields) + "}";
      first = false;
    }
    out += "]}" + std::string(b + 1 < model.blocks.size() ? ",\n" : "\n");
  }
  out += "  ],\n  \"branches\": [\n";
  for (size_t i = 0; i < model.branches.size(); ++i) {
    const BranchSite& site = model.branches[i];
    out += "    {\"site\": " + std::to_string(site.site) + ", \"statement\": " + JsonWriter::quote(site.statement) +
           ", \"at\": " + place(site.place) + ", \"reads\": " + fieldNames(model, site.fields) +
           ", \"predicted\": " + (site.predicted ? "true" : "false") + "}" +
           (i + 1 < model.branches.size() ? ",\n" : "\n");
  }
  out += "  ],\n  \"cached\": [";
  for (size_t i = 0; i < model.cached.size(); ++i)
    out += (i ? ", " : "") + std::string("{\"function\": ") + JsonWriter::quote(model.cached[i].name) +
           ", \"fields\": " + fieldNames(model, model.cached[i].fields) + "}";
  return out + "]\n}\n";
}

}  // namespace msspc
