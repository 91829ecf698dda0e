#include "io/c_header.h"
#include "io/atomic_file.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <set>
#include <sstream>
#include <variant>
#include <vector>

#include "common/overloaded.h"
#include "model/arx.h"
#include "model/elman.h"
#include "model/narx.h"
#include "model/narx_anfis.h"
#include "model/narx_mlp.h"

namespace airmotor {
namespace {

constexpr std::size_t kMaxPrefix = 64;
constexpr int kPerLine = 4;  // numbers per line of an array initialiser

// 17 significant digits, locale-independent (a Qt program runs under the user's LC_NUMERIC), and
// always with a '.' or an exponent so that C reads a double (keeps the sign of -0.0).
std::string cNumber(double v) {
  char buffer[64];
  const auto [end, ec] =
      std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 17);
  std::string s(buffer, ec == std::errc() ? end : buffer);
  if (s.find_first_of(".e") == std::string::npos) s.append(".0");
  return s;
}

// The shortest text that reads back as v (for the top comment).
std::string shortest(double v) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, ec == std::errc() ? end : buffer);
}

// Text for a C comment: no comment terminator, no line breaks.
std::string commentSafe(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  for (std::size_t at = s.find("*/"); at != std::string::npos; at = s.find("*/", at))
    s.replace(at, 2, "* /");
  // '@' starts the placeholders of the templates below.
  for (std::size_t at = s.find('@'); at != std::string::npos; at = s.find('@', at))
    s.replace(at, 1, "(at)");
  return s;
}

std::string upper(std::string s) {
  for (char& c : s)
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at)) {
    text.replace(at, from.size(), to);
    at += to.size();
  }
  return text;
}

// The templates' placeholders: @P the upper-case prefix, @p the prefix.
std::string expand(std::string text, const std::string& prefix) {
  text = replaceAll(std::move(text), "@P", upper(prefix));
  return replaceAll(std::move(text), "@p", prefix);
}

// Breaks the comment lines (" * ...") longer than 100 columns at spaces; a continuation keeps
// the line's indentation plus two.
std::string wrapComment(const std::string& text) {
  constexpr std::size_t kWidth = 100;
  std::istringstream in(text);
  std::string out, line;
  while (std::getline(in, line)) {
    const std::size_t indent = line.find_first_not_of(' ', 3);  // of the paragraph's first line
    while (line.size() > kWidth && line.rfind(" * ", 0) == 0 && indent != std::string::npos) {
      const std::size_t cut = line.rfind(' ', kWidth);
      if (cut == std::string::npos || cut <= indent + 2) break;
      out.append(line, 0, cut);
      out.append("\n");
      std::string rest(" * ");
      rest.append(indent - 3 + 2, ' ');
      rest.append(line, cut + 1);
      line = std::move(rest);
    }
    out.append(line);
    out.append("\n");
  }
  return out;
}

// The values of one array initialiser, kPerLine to a line, indented by four spaces.
std::string values(const std::vector<std::string>& items, std::size_t perLine = kPerLine) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    out.append(i % perLine == 0 ? "\n    " : " ");
    out.append(items[i]);
    if (i + 1 < items.size()) out.append(",");
  }
  return out;
}

std::vector<std::string> numbers(const double* v, std::size_t n) {
  std::vector<std::string> items;
  for (std::size_t i = 0; i < n; ++i)
    items.push_back(cNumber(v[i]));
  return items;
}

// "static const double NAME[SIZE] = {...};" with a comment line before it.
std::string doubleArray(const std::string& comment, const std::string& name,
                        const std::string& size, const std::vector<std::string>& items,
                        std::size_t perLine = kPerLine) {
  std::ostringstream out;
  out << "/* " << comment << " */\n"
      << "static const double " << name << '[' << size << "] = {" << values(items, perLine)
      << "};\n";
  return out.str();
}

std::string intArray(const std::string& comment, const std::string& name, const std::string& size,
                     const std::vector<int>& v, std::size_t perLine = 16) {
  std::vector<std::string> items;
  for (int x : v)
    items.push_back(std::to_string(x));
  std::ostringstream out;
  out << "/* " << comment << " */\n"
      << "static const int " << name << '[' << size << "] = {" << values(items, perLine) << "};\n";
  return out.str();
}

// mapminmax's pass-through rule of MinMaxScaling (signal/normalisation.cpp): a zero or
// non-finite range, or a gain above 1e14, leaves the channel unchanged in both directions.
bool passesThrough(const MinMaxScaling& s) {
  const double range = s.xMax - s.xMin;
  if (!std::isfinite(range) || range == 0.0) return true;
  return std::abs((s.yMax - s.yMin) / range) > 1e14;
}

bool finite(const MinMaxScaling& s) {
  return std::isfinite(s.xMin) && std::isfinite(s.xMax) && std::isfinite(s.yMin) &&
         std::isfinite(s.yMax);
}

// The parts that differ between model kinds: what the top comment says, the parameter arrays,
// and `@p_model_`, the model function on one regressor in the model's units (with the Elman
// context `h` as a second argument).
struct Body {
  std::string description;  // sentences for the top comment
  std::string parameters;   // macros and arrays
  std::string functions;    // @p_model_ and its helpers
  int hidden = 0;           // Elman context size, 0 for a feed-forward model
  bool scaled = true;       // false: the model works in engineering units (ANFIS)
};

std::string describeLayers(const std::vector<int>& hidden) {
  if (hidden.empty()) return "no hidden layer";
  std::string text = hidden.size() == 1 ? "one hidden layer of " : "hidden layers of ";
  for (std::size_t l = 0; l < hidden.size(); ++l) {
    if (l > 0) text.append(l + 1 == hidden.size() ? " and " : ", ");
    text.append(std::to_string(hidden[l]));
  }
  text.append(" tansig neurons");
  return text;
}

Body mlpBody(const NarxMlp& model) {
  const Mlp& mlp = model.mlp();
  const std::vector<int>& hidden = mlp.hiddenSizes();
  const bool satlin = mlp.outputActivation() == OutputActivation::SatLin;
  Body b;
  b.description = "NARX multilayer perceptron (narx-mlp): " + describeLayers(hidden) + ", " +
                  (satlin ? "satlin (clipped to [-1, 1])" : "purelin (linear)") + " output neuron" +
                  (mlp.hasBypass() ? " with a linear bypass" : "") + ", " +
                  std::to_string(mlp.parameterCount()) +
                  " parameters, working on the normalised regressor.";
  const double* p = mlp.parameters().data();
  std::ostringstream params, f;
  f << "/* The network on a normalised regressor: tanh layers, then the output neuron. */\n"
    << "static inline double @p_model_(const double x[@P_REGRESSORS]) {\n";
  std::string in = "x";
  std::size_t inputs = std::size_t(mlp.inputCount());
  for (std::size_t l = 0; l <= hidden.size(); ++l) {
    const bool output = l == hidden.size();
    const std::size_t n = output ? 1 : std::size_t(hidden[l]);
    const std::string name = output ? "@p_output" : "@p_layer" + std::to_string(l + 1);
    const std::string size = std::to_string(n) + " * " + std::to_string(inputs);
    params << doubleArray(output ? "Output neuron: its weights."
                                 : "Hidden layer " + std::to_string(l + 1) + ": " +
                                       std::to_string(n) + " neurons x " + std::to_string(inputs) +
                                       " inputs, row by row (neuron i's weights at [i * " +
                                       std::to_string(inputs) + "]).",
                          name + "_weights", output ? std::to_string(inputs) : size,
                          numbers(p, n * inputs));
    p += n * inputs;
    params << doubleArray(output ? "Output neuron: its bias." : "Its biases.",
                          name + (output ? "_bias" : "_biases"), std::to_string(n), numbers(p, n));
    p += n;
    if (!output) {
      // append, not operator+: GCC 12 warns falsely (-Wstringop-overflow) on "a" + to_string.
      const std::string a = std::string("a").append(std::to_string(l + 1));
      f << "  double " << a << '[' << n << "];\n"
        << "  for (int i = 0; i < " << n << "; ++i) {\n"
        << "    double z = 0.0;\n"
        << "    for (int j = 0; j < " << inputs << "; ++j) z += " << name << "_weights[i * "
        << inputs << " + j] * " << in << "[j];\n"
        << "    " << a << "[i] = tanh(z + " << name << "_biases[i]);\n"
        << "  }\n";
      in = a;
      inputs = n;
    } else {
      f << "  double z = 0.0;\n"
        << "  for (int j = 0; j < " << inputs << "; ++j) z += @p_output_weights[j] * " << in
        << "[j];\n"
        << "  z += @p_output_bias[0];\n";
      if (mlp.hasBypass()) {
        const auto r = std::size_t(mlp.inputCount());
        params << doubleArray(
            "The linear bypass: each regressor's direct weight to the output "
            "neuron.",
            "@p_bypass_weights", std::to_string(r), numbers(p, r));
        p += r;
        f << "  for (int j = 0; j < " << r << "; ++j) z += @p_bypass_weights[j] * x[j];\n";
      }
      if (satlin)
        f << "  return z < -1.0 ? -1.0 : (1.0 < z ? 1.0 : z); /* satlin */\n";
      else
        f << "  return z; /* purelin */\n";
    }
  }
  f << "}\n";
  b.parameters = params.str();
  b.functions = f.str();
  return b;
}

Body elmanBody(const ElmanModel& model) {
  const ElmanNetwork& net = model.network();
  const int h = net.hiddenCount();
  const int r = net.inputCount();
  Body b;
  b.hidden = h;
  b.description = "Elman recurrent network (elman): " + std::to_string(h) +
                  " tansig hidden neurons whose previous outputs (the context, kept in the "
                  "state) are fed back, a linear output, " +
                  std::to_string(net.parameterCount()) +
                  " parameters, fed the normalised NARX regressor.";
  const std::string hs = std::to_string(h), rs = std::to_string(r);
  std::ostringstream params;
  params << doubleArray(
                "W_x (" + hs + " x " + rs + "), column-major: W_x(i, j) at [i + " + hs + " * j].",
                "@p_input_weights", hs + " * " + rs,
                numbers(net.inputWeights().data(), std::size_t(h) * std::size_t(r)))
         << doubleArray("W_c (" + hs + " x " + hs + "), the context weights, column-major.",
                        "@p_context_weights", hs + " * " + hs,
                        numbers(net.contextWeights().data(), std::size_t(h) * std::size_t(h)))
         << doubleArray("b_h, the hidden biases.", "@p_hidden_biases", hs,
                        numbers(net.hiddenBias().data(), std::size_t(h)))
         << doubleArray("w_o, the output weights.", "@p_output_weights", hs,
                        numbers(net.outputWeights().data(), std::size_t(h)));
  const double bias = net.outputBias();
  params << doubleArray("b_o, the output bias.", "@p_output_bias", "1", numbers(&bias, 1));
  b.parameters = params.str();
  b.functions = R"(/* h <- tanh(W_x x + W_c h + b_h): the hidden layer's step from the context h. */
static inline void @p_hidden_(const double x[@P_REGRESSORS], double h[@P_HIDDEN]) {
  double a[@P_HIDDEN];
  for (int i = 0; i < @P_HIDDEN; ++i) {
    double zx = 0.0, zc = 0.0;
    for (int j = 0; j < @P_REGRESSORS; ++j) zx += @p_input_weights[i + @P_HIDDEN * j] * x[j];
    for (int j = 0; j < @P_HIDDEN; ++j) zc += @p_context_weights[i + @P_HIDDEN * j] * h[j];
    a[i] = zx + zc + @p_hidden_biases[i];
  }
  for (int i = 0; i < @P_HIDDEN; ++i) h[i] = tanh(a[i]);
}

/* The network on a normalised regressor; moves the context h one step on. */
static inline double @p_model_(const double x[@P_REGRESSORS], double h[@P_HIDDEN]) {
  @p_hidden_(x, h);
  double y = 0.0;
  for (int i = 0; i < @P_HIDDEN; ++i) y += @p_output_weights[i] * h[i];
  return y + @p_output_bias[0];
}
)";
  return b;
}

Body arxBody(const ArxModel& model) {
  const Eigen::VectorXd& c = model.coefficients();
  Body b;
  b.description = "linear ARX model (arx): y = a . regressor + c on the normalised regressor, " +
                  std::to_string(c.size()) + " coefficients.";
  b.parameters = doubleArray(
      "The coefficients in the regressor's order, then the constant c (normalised units).",
      "@p_coefficients", "@P_REGRESSORS + 1", numbers(c.data(), std::size_t(c.size())));
  b.functions = R"(/* The linear model on a normalised regressor. */
static inline double @p_model_(const double x[@P_REGRESSORS]) {
  double y = 0.0;
  for (int i = 0; i < @P_REGRESSORS; ++i) y += @p_coefficients[i] * x[i];
  return y + @p_coefficients[@P_REGRESSORS];
}
)";
  return b;
}

int kindCode(MembershipKind kind) {
  switch (kind) {
    case MembershipKind::GBell:
      return 0;
    case MembershipKind::Gauss:
      return 1;
    case MembershipKind::Triangle:
      return 2;
    case MembershipKind::Trapezoid:
      return 3;
  }
  return 0;
}

// A range end: HUGE_VAL (math.h's infinity) for an unbounded one.
std::string rangeEnd(double v) {
  if (std::isfinite(v)) return cNumber(v);
  return v > 0 ? "HUGE_VAL" : "-HUGE_VAL";
}

Body anfisBody(const NarxAnfis& model) {
  const Anfis& anfis = model.anfis();
  const int n = anfis.inputCount();
  Body b;
  b.scaled = false;
  std::set<std::string> kinds;
  std::vector<int> mfInput, mfKind;
  std::vector<std::string> mfParameters;
  std::vector<int> firstMf;  // per input, the index of its first MF in the flat lists
  for (int j = 0; j < n; ++j) {
    const auto& list = anfis.memberships()[std::size_t(j)];
    firstMf.push_back(static_cast<int>(mfInput.size()));
    for (const Membership& m : list) {
      kinds.insert(membershipKindName(m.kind));
      mfInput.push_back(j);
      mfKind.push_back(kindCode(m.kind));
      for (int q = 0; q < 4; ++q)
        mfParameters.push_back(q < m.parameterCount() ? cNumber(m.p[std::size_t(q)]) : "0.0");
    }
  }
  std::string kindList;
  for (const std::string& k : kinds) {
    if (!kindList.empty()) kindList.append(", ");
    kindList.append(k);
  }
  b.description = "ANFIS (anfis): first-order Takagi-Sugeno-Kang fuzzy model of " +
                  std::to_string(anfis.ruleCount()) + " rules on " + std::to_string(n) +
                  " regressors (" + kindList +
                  " membership functions, product AND, weighted average of linear "
                  "consequents), in engineering units; each regressor is clipped to its range "
                  "first, as MATLAB's evalfis does.";
  std::vector<std::string> lo, hi;
  for (int j = 0; j < n; ++j) {
    lo.push_back(rangeEnd(anfis.rangeLow()(j)));
    hi.push_back(rangeEnd(anfis.rangeHigh()(j)));
  }
  std::vector<int> ruleMfs;
  std::vector<std::string> consequents;
  for (const Anfis::Rule& rule : anfis.rules()) {
    for (int j = 0; j < n; ++j)
      ruleMfs.push_back(firstMf[std::size_t(j)] + rule.mf[std::size_t(j)]);
    for (Eigen::Index q = 0; q < rule.consequent.size(); ++q)
      consequents.push_back(cNumber(rule.consequent(q)));
  }
  std::ostringstream params;
  params << "#define @P_RULES " << anfis.ruleCount() << " /* rules */\n"
         << "#define @P_MFS " << mfInput.size() << " /* membership functions, all inputs */\n\n"
         << doubleArray("Each regressor's range (clipped to it; HUGE_VAL: unbounded).",
                        "@p_range_low", "@P_REGRESSORS", lo)
         << doubleArray("", "@p_range_high", "@P_REGRESSORS", hi)
         << intArray("The regressor each membership function belongs to.", "@p_mf_input", "@P_MFS",
                     mfInput)
         << intArray(
                "Its kind: 0 gbellmf {a, b, c}, 1 gaussmf {sigma, c}, 2 trimf {a, b, c}, "
                "3 trapmf {a, b, c, d}.",
                "@p_mf_kind", "@P_MFS", mfKind)
         << doubleArray("Its parameters in MATLAB's order at [4 * k] (unused ones 0).",
                        "@p_mf_parameters", "@P_MFS * 4", mfParameters)
         << intArray(
                "Rule r's membership function of regressor j at [r * @P_REGRESSORS + j] "
                "(an index into the lists above).",
                "@p_rule_mfs", "@P_RULES * @P_REGRESSORS", ruleMfs, std::size_t(n))
         << doubleArray(
                "Rule r's consequent at [r * (@P_REGRESSORS + 1)]: one coefficient per "
                "regressor, then the constant.",
                "@p_consequents", "@P_RULES * (@P_REGRESSORS + 1)", consequents,
                n + 1 <= 6 ? std::size_t(n + 1) : std::size_t(kPerLine));
  b.parameters = replaceAll(params.str(), "/*  */\n", "");
  b.functions = R"(/* One membership function of a kind above at x. */
static inline double @p_membership_(int kind, const double* p, double x) {
  switch (kind) {
    case 0: /* gbellmf: 1 / (1 + |(x - c) / a|^(2b)) */
      return 1.0 / (1.0 + pow(fabs((x - p[2]) / p[0]), 2.0 * p[1]));
    case 1: { /* gaussmf: exp(-(x - c)^2 / (2 sigma^2)) */
      const double t = (x - p[1]) / p[0];
      return exp(-0.5 * t * t);
    }
    case 2: /* trimf */
      if (x == p[1]) return 1.0;
      if (x > p[0] && x < p[1]) return (x - p[0]) / (p[1] - p[0]);
      if (x > p[1] && x < p[2]) return (p[2] - x) / (p[2] - p[1]);
      return 0.0;
    default: /* trapmf */
      if (x >= p[1] && x <= p[2]) return 1.0;
      if (x > p[0] && x < p[1]) return (x - p[0]) / (p[1] - p[0]);
      if (x > p[2] && x < p[3]) return (p[3] - x) / (p[3] - p[2]);
      return 0.0;
  }
}

/* The fuzzy model on a regressor in engineering units. When no rule fires, the mean of the
   rules' outputs. */
static inline double @p_model_(const double input[@P_REGRESSORS]) {
  double x[@P_REGRESSORS];
  double mu[@P_MFS];
  for (int j = 0; j < @P_REGRESSORS; ++j) {
    const double v = input[j];
    x[j] = v < @p_range_low[j] ? @p_range_low[j] : (@p_range_high[j] < v ? @p_range_high[j] : v);
  }
  for (int k = 0; k < @P_MFS; ++k)
    mu[k] = @p_membership_(@p_mf_kind[k], @p_mf_parameters + 4 * k, x[@p_mf_input[k]]);
  double sum = 0.0, weighted = 0.0, mean = 0.0;
  for (int r = 0; r < @P_RULES; ++r) {
    const double* c = @p_consequents + r * (@P_REGRESSORS + 1);
    double w = 1.0;
    double f = c[@P_REGRESSORS];
    for (int j = 0; j < @P_REGRESSORS; ++j) {
      w *= mu[@p_rule_mfs[r * @P_REGRESSORS + j]];
      f += c[j] * x[j];
    }
    sum += w;
    weighted += w * f;
    mean += f;
  }
  return sum > 1e-300 ? weighted / sum : mean / @P_RULES;
}
)";
  return b;
}

// The normalisation arrays and the scaling functions (identity for a model in engineering
// units).
std::string scalingText(const Model& model, bool scaled) {
  if (!scaled) {
    return R"(/* The model works in engineering units: no normalisation. */
static inline double @p_scale_input_(int j, double u) {
  (void)j;
  return u;
}
static inline double @p_scale_output_(double y) { return y; }
static inline double @p_unscale_output_(double y) { return y; }
)";
  }
  const Normalisation& n = model.normalisation();
  std::vector<std::string> in;
  std::vector<int> pass;
  for (const MinMaxScaling& s : n.inputs) {
    for (double v : {s.xMin, s.xMax, s.yMin, s.yMax})
      in.push_back(cNumber(v));
    pass.push_back(passesThrough(s) ? 1 : 0);
  }
  const MinMaxScaling& o = n.outputs[0];
  std::ostringstream out;
  out << "/* Normalisation, as MATLAB's mapminmax: v = (y_max - y_min) (x - x_min) / (x_max - "
         "x_min)\n"
         "   + y_min maps an engineering value x to the model's v; a channel marked constant "
         "passes\n"
         "   through unchanged. */\n"
      << doubleArray("Per input channel j at [4 * j]: {x_min, x_max, y_min, y_max}.",
                     "@p_input_scaling", "@P_INPUTS * 4", in)
      << intArray("Per input channel: 1 when it passes through unchanged.", "@p_input_constant",
                  "@P_INPUTS", pass)
      << doubleArray("The output: {x_min, x_max, y_min, y_max}.", "@p_output_scaling", "4",
                     {cNumber(o.xMin), cNumber(o.xMax), cNumber(o.yMin), cNumber(o.yMax)})
      << "#define @P_OUTPUT_CONSTANT " << (passesThrough(o) ? 1 : 0)
      << " /* 1: the output passes through unchanged */\n\n"
      << R"(/* lo + (hi - lo) t, exact at t = 0 and t = 1. */
static inline double @p_lerp_(double lo, double hi, double t) {
  return t <= 0.5 ? lo + (hi - lo) * t : hi - (hi - lo) * (1.0 - t);
}
static inline double @p_scale_input_(int j, double u) {
  const double* s = @p_input_scaling + 4 * j;
  if (@p_input_constant[j]) return u;
  return @p_lerp_(s[2], s[3], (u - s[0]) / (s[1] - s[0]));
}
static inline double @p_scale_output_(double y) {
  const double* s = @p_output_scaling;
  if (@P_OUTPUT_CONSTANT) return y;
  return @p_lerp_(s[2], s[3], (y - s[0]) / (s[1] - s[0]));
}
static inline double @p_unscale_output_(double v) {
  const double* s = @p_output_scaling;
  if (@P_OUTPUT_CONSTANT) return v;
  return @p_lerp_(s[0], s[1], (v - s[2]) / (s[3] - s[2]));
}
)";
  return out.str();
}

// The top comment: what the model is, its units, how to call it.
std::string topComment(const Model& model, const CHeaderOptions& options, const Body& body) {
  const NarxStructure& s = model.structure();
  std::ostringstream c;
  c << "/* " << options.prefix << ".h: a model of the Air Motor Workbench as plain C";
  if (!options.source.empty()) c << ", exported from " << commentSafe(options.source);
  c << "\n * by `airmotor export --c`. C99 or C++; <math.h> and <stddef.h> only; no allocation, "
       "no\n * mutable globals: all state lives in a struct the caller owns, so it is "
       "reentrant.\n *\n";
  c << " * Model: " << body.description << "\n *\n";
  const std::vector<std::string> names = narxRegressorNames(s);
  c << " * Structure: ny = " << s.ny << " output lags, nu = " << s.nu
    << " input lags per input, nk = " << s.nk << " input delay, " << s.inputs << " input"
    << (s.inputs == 1 ? "" : "s") << ":\n *   y(k) = f(";
  for (std::size_t i = 0; i < names.size(); ++i)
    c << (i ? ", " : "") << names[i];
  c << ")\n";
  c << " * Units: every function takes and returns engineering units (those of the data the "
       "model\n * was identified on)";
  if (body.scaled) c << "; the normalisation is applied inside";
  c << ".\n";
  if (const ModelData* d = options.data) {
    c << " * Data the model was identified on:";
    if (d->ts > 0) c << " sample time " << shortest(d->ts) << " s;";
    const auto columns = [](const std::vector<std::string>& names,
                            const std::vector<std::string>& units) {
      std::string text;
      for (std::size_t j = 0; j < names.size(); ++j)
        text += (j ? ", " : "") + commentSafe(names[j]) + " (" +
                (j < units.size() && !units[j].empty() ? commentSafe(units[j]) : "no unit") + ")";
      return text;
    };
    if (!d->inputColumns.empty() && !d->outputColumns.empty()) {
      // The record's columns in the order of u[] and y (issue 22).
      c << " input" << (d->inputColumns.size() > 1 ? "s u[] = " : " u = ")
        << columns(d->inputColumns, d->inputUnits)
        << "; output y = " << columns(d->outputColumns, d->outputUnits);
    } else {
      c << " input" << (s.inputs > 1 ? " 1" : "") << " unit "
        << (d->inputUnit.empty() ? "(none given)" : commentSafe(d->inputUnit)) << "; output unit "
        << (d->outputUnit.empty() ? "(none given)" : commentSafe(d->outputUnit));
    }
    if (!d->plant.empty()) c << "; plant " << commentSafe(d->plant);
    c << ".\n";
  } else {
    c << " * No sample time or units were recorded with the model (its file has no \"data\" "
         "block).\n";
  }
  const bool elman = body.hidden > 0;
  // One paragraph per line; wrapComment() breaks them.
  c << " *\n"
    << " * Free run (the model as a plant; Model::simulate, ModelStepper):\n"
    << " *   @p_state st;\n"
    << " *   @p_init(&st, y_rest, u_rest);\n"
    << " *   for every sample k: y_next = @p_step(&st, u, NULL);\n"
    << " *   @p_init puts the model at rest: every past output y_rest, every past input of "
       "channel j u_rest[j]"
    << (elman ? ", the context at its fixed point there" : "")
    << ". @p_step takes u[@P_INPUTS] = u(k), the inputs applied from sample k to k+1, and "
       "returns the predicted y(k+1), which it feeds back into the state's output history. "
       "With nk = 0, y(k+1) needs u(k+1): pass it as the third argument, or NULL to hold u "
       "(zero-order hold).\n"
    << " *   From a record instead: @p_start(&st, y_past, u_past) sets the state at sample k, "
       "y_past[i] = y(k-i) for i < @P_NY and u_past[j * @P_U_PAST + m] = u_j(k-1-m) for "
       "m < @P_U_PAST"
    << (elman ? ", the context zero" : "")
    << "; then @p_step(&st, u(k), u(k+1)) = y(k+1). Started at k = max(@P_MAX_LAG - 1, 0), "
       "the steps give Model::simulate's outputs"
    << (s.maxLag() == 0 ? " (maxLag = 0: from k = -1, with any u and u(0) as the third argument)"
                        : "")
    << ".\n"
    << " *\n"
    << " * One step ahead (measured outputs in the regressor; Model::predictOsa):\n"
    << " *   y_hat = @p_osa(y_past, u_history" << (elman ? ", context" : "") << ");\n"
    << " *   gives y(k) from y_past[i] = y(k-1-i) for i < @P_NY and "
       "u_history[j * @P_U_HISTORY + m] = u_j(k-m) for m < @P_U_HISTORY (only the last nu "
       "values of each input are read)."
    << (elman ? " context[@P_HIDDEN] is the recurrent state, kept by the caller: zero before "
                "the first prediction of a record (sample @P_MAX_LAG), then updated by every "
                "call."
              : "")
    << "\n"
    << " *\n"
    << " * Arrays of zero length (y_past with ny = 0) may be NULL.\n */\n";
  return wrapComment(expand(c.str(), options.prefix));
}

std::string structureText(const NarxStructure& s, int hidden) {
  std::ostringstream t;
  t << "/* Lags: y(k) = f(y(k-1) .. y(k-ny), u_j(k-nk) .. u_j(k-nk-nu+1) for every input j). */\n"
    << "#define @P_NY " << s.ny << " /* output lags */\n"
    << "#define @P_NU " << s.nu << " /* input lags per input */\n"
    << "#define @P_NK " << s.nk << " /* input delay, samples */\n"
    << "#define @P_INPUTS " << s.inputs << " /* input channels */\n"
    << "/* max(ny, nk + nu - 1): the samples before the first prediction */\n"
    << "#define @P_MAX_LAG " << s.maxLag() << "\n"
    << "#define @P_REGRESSORS " << s.regressorSize() << " /* ny + nu * inputs */\n"
    << "/* nk + nu: per input, the values @p_osa reads, u(k) .. u(k-nk-nu+1) */\n"
    << "#define @P_U_HISTORY " << s.nk + s.nu << "\n"
    << "/* max(nk + nu - 2, 0): per input, the past inputs of the state, u(k-1) .. u(k-nk-nu+2) "
       "*/\n"
    << "#define @P_U_PAST " << std::max(s.nk + s.nu - 2, 0) << "\n";
  if (hidden > 0) t << "#define @P_HIDDEN " << hidden << " /* Elman context size */\n";
  return t.str();
}

// The state struct and the functions every model has, on top of @p_model_.
std::string commonText(const NarxStructure& s, int hidden) {
  const std::string modelArgs = hidden > 0 ? ", s->h" : "";
  std::ostringstream t;
  t << "/* The state of a free run at sample k, in the model's units: the outputs y(k), "
       "y(k-1), ..,\n"
       "   the inputs before u(k)"
    << (hidden > 0 ? ", and the Elman context" : "")
    << ". Owned by the caller; set by @p_init or @p_start. */\n"
    << "typedef struct @p_state {\n"
    << "  double y[" << std::max(s.ny, 1) << "]; /* y(k-i) at [i], i < @P_NY */\n"
    << "  double u[@P_INPUTS][" << std::max(s.nk + s.nu - 2, 1)
    << "]; /* u_j(k-1-m) at [j][m], m < @P_U_PAST */\n";
  if (hidden > 0) t << "  double h[@P_HIDDEN]; /* the context: the hidden layer's last output */\n";
  t << "} @p_state;\n\n";

  t << R"(/* At rest: every past output y_rest and every past input of channel j u_rest[j]
   (ModelStepper::reset(y, u)).)"
    << (hidden > 0 ? R"( The context is the hidden layer's fixed point for that constant
   regressor, iterated from zero until it moves by at most 1e-15 (at most 10000 times).)"
                   : "")
    << R"( */
static inline void @p_init(@p_state* s, double y_rest, const double u_rest[]) {
  for (int i = 0; i < @P_NY; ++i) s->y[i] = @p_scale_output_(y_rest);
  for (int j = 0; j < @P_INPUTS; ++j)
    for (int m = 0; m < @P_U_PAST; ++m) s->u[j][m] = @p_scale_input_(j, u_rest[j]);
)";
  if (hidden > 0) {
    t << R"(  double x[@P_REGRESSORS];
  int n = 0;
  for (int i = 0; i < @P_NY; ++i) x[n++] = @p_scale_output_(y_rest);
  for (int j = 0; j < @P_INPUTS; ++j)
    for (int i = 0; i < @P_NU; ++i) x[n++] = @p_scale_input_(j, u_rest[j]);
  for (int i = 0; i < @P_HIDDEN; ++i) s->h[i] = 0.0;
  for (int iteration = 0; iteration < 10000; ++iteration) {
    double previous[@P_HIDDEN];
    double change = 0.0;
    for (int i = 0; i < @P_HIDDEN; ++i) previous[i] = s->h[i];
    @p_hidden_(x, s->h);
    for (int i = 0; i < @P_HIDDEN; ++i) {
      const double d = fabs(s->h[i] - previous[i]);
      if (d > change) change = d;
    }
    if (change <= 1e-15) break;
  }
)";
  }
  t << R"(}

/* The state at sample k of a record: y_past[i] = y(k-i) for i < @P_NY, u_past[j * @P_U_PAST + m] =
   u_j(k-1-m) for m < @P_U_PAST)"
    << (hidden > 0 ? ", the context zero (as Model::simulate starts it)" : "") << R"(. */
static inline void @p_start(@p_state* s, const double y_past[], const double u_past[]) {
  for (int i = 0; i < @P_NY; ++i) s->y[i] = @p_scale_output_(y_past[i]);
  for (int j = 0; j < @P_INPUTS; ++j)
    for (int m = 0; m < @P_U_PAST; ++m) s->u[j][m] = @p_scale_input_(j, u_past[j * @P_U_PAST + m]);
)";
  if (hidden > 0) t << "  for (int i = 0; i < @P_HIDDEN; ++i) s->h[i] = 0.0;\n";
  t << R"(}

/* One sample of the free run: y(k+1) for the inputs u(k) (u[j], one per channel), the state
   moved to sample k+1 with y(k+1) in its output history. u_next = u(k+1) is read only when
   nk = 0; NULL holds u. A non-finite output is returned as it is. */
static inline double @p_step(@p_state* s, const double u[], const double u_next[]) {
  double x[@P_REGRESSORS];
  double now[@P_INPUTS];
  int n = 0;
  if (u_next == NULL) u_next = u;
  for (int i = 0; i < @P_NY; ++i) x[n++] = s->y[i];
  for (int j = 0; j < @P_INPUTS; ++j) {
    now[j] = @p_scale_input_(j, u[j]);
    const double next = @P_NK == 0 ? @p_scale_input_(j, u_next[j]) : now[j];
    for (int i = 0; i < @P_NU; ++i) {
      const int m = @P_NK + i - 1; /* the regressor's u_j(k+1-nk-i) is u_j(k-m) */
      x[n++] = m < 0 ? next : (m == 0 ? now[j] : s->u[j][m - 1]);
    }
  }
  const double y = @p_model_(x)"
    << modelArgs << R"();
  for (int i = @P_NY - 1; i > 0; --i) s->y[i] = s->y[i - 1];
  if (@P_NY > 0) s->y[0] = y;
  for (int j = 0; j < @P_INPUTS; ++j) {
    for (int m = @P_U_PAST - 1; m > 0; --m) s->u[j][m] = s->u[j][m - 1];
    if (@P_U_PAST > 0) s->u[j][0] = now[j];
  }
  return @p_unscale_output_(y);
}

/* One step ahead: y_hat(k) from the measured y_past[i] = y(k-1-i), i < @P_NY, and
   u_history[j * @P_U_HISTORY + m] = u_j(k-m), m < @P_U_HISTORY)"
    << (hidden > 0 ? R"(; context[@P_HIDDEN], zero before the
   first prediction of a record, is carried from call to call)"
                   : "")
    << R"(. */
static inline double @p_osa(const double y_past[], const double u_history[])"
    << (hidden > 0 ? ", double context[@P_HIDDEN]" : "") << R"() {
  double x[@P_REGRESSORS];
  int n = 0;
  for (int i = 0; i < @P_NY; ++i) x[n++] = @p_scale_output_(y_past[i]);
  for (int j = 0; j < @P_INPUTS; ++j)
    for (int i = 0; i < @P_NU; ++i)
      x[n++] = @p_scale_input_(j, u_history[j * @P_U_HISTORY + @P_NK + i]);
  return @p_unscale_output_(@p_model_(x)"
    << (hidden > 0 ? ", context" : "") << R"());
}
)";
  return t.str();
}

}  // namespace

std::string CHeaderOptions::macroPrefix() const {
  return upper(prefix);
}

std::string CHeaderOptions::validate() const {
  const auto letter = [](char c) {
    return c == '_' || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
  };
  const bool ok = !prefix.empty() && prefix.size() <= kMaxPrefix && letter(prefix.front()) &&
                  std::all_of(prefix.begin(), prefix.end(),
                              [&](char c) { return letter(c) || (c >= '0' && c <= '9'); });
  if (ok) return {};
  return "The C prefix '" + commentSafe(prefix) +
         "' is not a C identifier of at most 64 characters (a letter or '_' first, then "
         "letters, digits and '_').";
}

Result<std::string> cHeaderText(const Model& model, const CHeaderOptions& options) {
  if (std::string e = options.validate(); !e.empty()) return Error{e};
  // Every size macro is a small non-negative int only for lags within NarxStructure's limits
  // (issue 17: nk = 2^31 - 1 once gave negative ones); a model always has them, checked all
  // the same as the header is for a compiler that trusts it.
  if (std::string e = model.structure().validate(); !e.empty()) return Error{e};
  if (!model.parameters().allFinite())
    return Error{"The " + model.type() +
                 " model has parameters that are not finite numbers; it has no C form."};
  const Body body = std::visit(Overloaded{[](const NarxMlp* m) { return mlpBody(*m); },
                                          [](const ElmanModel* m) { return elmanBody(*m); },
                                          [](const ArxModel* m) { return arxBody(*m); },
                                          [](const NarxAnfis* m) { return anfisBody(*m); }},
                               model.concrete());
  if (body.scaled) {
    const Normalisation& n = model.normalisation();
    const bool ok = std::all_of(n.inputs.begin(), n.inputs.end(), finite) && !n.outputs.empty() &&
                    finite(n.outputs[0]);
    if (!ok) return Error{"The model's normalisation has values that are not finite numbers."};
  }
  const NarxStructure& s = model.structure();
  const std::string guard = options.macroPrefix() + "_H";
  std::string text = topComment(model, options, body);
  text.append("#ifndef " + guard + "\n#define " + guard + "\n\n");
  text.append("#include <math.h>\n#include <stddef.h>\n\n");
  text.append("#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n");
  text.append(structureText(s, body.hidden));
  text.append("\n");
  text.append(scalingText(model, body.scaled));
  text.append("\n");
  text.append(body.parameters);
  text.append("\n");
  text.append(body.functions);
  text.append("\n");
  text.append(commonText(s, body.hidden));
  text.append("\n#ifdef __cplusplus\n}\n#endif\n\n#endif /* " + guard + " */\n");
  return expand(std::move(text), options.prefix);
}

Status writeCHeader(const QString& path, const Model& model, const CHeaderOptions& options) {
  Result<std::string> text = cHeaderText(model, options);
  if (!text) return Error{path.toStdString() + ": " + text.message()};
  return writeFileAtomically(path, QByteArray::fromStdString(*text));
}

}  // namespace airmotor
