// The C header of a model of several outputs (io/c_header.h): the members' headers and a joint
// state that feeds each member the others' outputs.
#include <sstream>

#include "io/atomic_file.h"
#include "io/c_header.h"

namespace airmotor {

Result<std::string> cHeaderText(const MimoModel& model, const CHeaderOptions& options) {
  if (std::string e = options.validate(); !e.empty()) return Error{e};
  const std::string& p = options.prefix;
  const std::string upper = options.macroPrefix();
  const int outputs = model.outputCount(), inputs = model.inputCount();
  std::ostringstream c;
  c << "/* A model of " << outputs << " outputs and " << inputs
    << " inputs (airmotor \"mimo\"): member i predicts output i from its own past, the inputs\n"
       "   and the other outputs' past, read as inputs after the real ones, in order. "
    << p << "_init and " << p << "_step\n   run all members together. */\n";
  c << "#ifndef " << upper << "_H\n#define " << upper << "_H\n\n";
  for (int i = 0; i < outputs; ++i) {
    CHeaderOptions member = options;
    member.prefix = p + "_out" + std::to_string(i);
    member.data = i == 0 ? options.data : nullptr;
    Result<std::string> text = cHeaderText(model.member(i), member);
    if (!text) return Error{"output " + std::to_string(i) + ": " + text.message()};
    c << *text << '\n';
  }
  c << "#define " << upper << "_OUTPUTS " << outputs << "\n#define " << upper << "_INPUTS "
    << inputs << "\n#define " << upper << "_MAX_LAG " << model.maxLag() << "\n\n";
  c << "typedef struct " << p << "_state {\n";
  for (int i = 0; i < outputs; ++i)
    c << "  " << p << "_out" << i << "_state out" << i << ";\n";
  c << "  double y[" << upper << "_OUTPUTS]; /* y(k) of every output */\n} " << p << "_state;\n\n";
  // Member i's inputs: u, then every output but i.
  const auto fill = [&](const char* u, const char* y, int i) {
    std::ostringstream f;
    f << "  for (int j = 0; j < " << upper << "_INPUTS; ++j) v[j] = " << u << "[j];\n"
      << "  {\n    int c = " << upper << "_INPUTS;\n    for (int l = 0; l < " << upper
      << "_OUTPUTS; ++l)\n      if (l != " << i << ") v[c++] = " << y << "[l];\n  }\n";
    return f.str();
  };
  c << "/* At rest: output i at y_rest[i] for ever, the inputs at u_rest. */\n"
    << "static inline void " << p << "_init(" << p
    << "_state* s, const double y_rest[], const double u_rest[]) {\n"
    << "  double v[" << upper << "_INPUTS + " << upper << "_OUTPUTS - 1];\n";
  for (int i = 0; i < outputs; ++i)
    c << fill("u_rest", "y_rest", i) << "  " << p << "_out" << i << "_init(&s->out" << i
      << ", y_rest[" << i << "], v);\n";
  c << "  for (int l = 0; l < " << upper << "_OUTPUTS; ++l) s->y[l] = y_rest[l];\n}\n\n";
  c << "/* One sample: y(k+1) of every output into y_next from the inputs u(k) and the outputs\n"
       "   y(k) the state holds; then the state is at k+1. */\n"
    << "static inline void " << p << "_step(" << p
    << "_state* s, const double u[], double y_next[]) {\n"
    << "  double v[" << upper << "_INPUTS + " << upper << "_OUTPUTS - 1];\n";
  for (int i = 0; i < outputs; ++i)
    c << fill("u", "s->y", i) << "  y_next[" << i << "] = " << p << "_out" << i << "_step(&s->out"
      << i << ", v, v);\n";
  c << "  for (int l = 0; l < " << upper << "_OUTPUTS; ++l) s->y[l] = y_next[l];\n}\n\n";
  c << "#endif /* " << upper << "_H */\n";
  return c.str();
}

Status writeCHeader(const QString& path, const MimoModel& model, const CHeaderOptions& options) {
  Result<std::string> text = cHeaderText(model, options);
  if (!text) return Error{path.toStdString() + ": " + text.message()};
  return writeFileAtomically(path, QByteArray::fromStdString(*text));
}

}  // namespace airmotor
