#include "io/fis.h"
#include "io/atomic_file.h"

#include "io/message_text.h"

#include <QFile>
#include <QRegularExpression>
#include <QStringList>
#include <cstdio>
#include <map>
#include <sstream>

#include "model/narx.h"

namespace airmotor {

namespace {

QString fisNumber(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return QString::fromLatin1(text);
}

// The regressor names as Qt strings.
QStringList regressorNames(const NarxStructure& s) {
  QStringList names;
  for (const std::string& n : narxRegressorNames(s))
    names << QString::fromStdString(n);
  return names;
}

// The most inputs (regressors) a .fis file has: far more than any grid-partitioned ANFIS
// (2 MFs on 20 inputs are already a million rules), and few enough that what NumInputs sizes
// before the [InputJ] sections are read stays small (issue 17).
constexpr int kMaxFisInputs = 1000;

// A regressor's name, y(k-3) or u2(k-1): the signal, and the lag (empty for "(k)").
const QRegularExpression& regressorPattern() {
  static const QRegularExpression re(QStringLiteral("^(y|u\\d*)\\(k(?:-(\\d+))?\\)$"));
  return re;
}

// The structure whose regressor names are `names`, when there is one. Every lag in them must
// be at most NarxStructure::kMaxLag (checked by the caller), so that it converts to an int.
std::optional<NarxStructure> structureFromNames(const QStringList& names) {
  const QRegularExpression& re = regressorPattern();
  NarxStructure s;
  s.ny = 0;
  std::vector<QString> inputs;
  std::map<QString, std::vector<int>> lags;
  for (const QString& n : names) {
    const QRegularExpressionMatch m = re.match(n);
    if (!m.hasMatch()) return std::nullopt;
    const QString signal = m.captured(1);
    const int lag = m.captured(2).isEmpty() ? 0 : m.captured(2).toInt();
    if (signal == QLatin1String("y")) {
      ++s.ny;
    } else {
      if (!lags.count(signal)) inputs.push_back(signal);
      lags[signal].push_back(lag);
    }
  }
  if (inputs.empty()) return std::nullopt;
  s.inputs = static_cast<int>(inputs.size());
  s.nu = static_cast<int>(lags[inputs.front()].size());
  s.nk = lags[inputs.front()].front();
  if (!s.validate().empty() || regressorNames(s) != names) return std::nullopt;
  return s;
}

class Parser {
 public:
  Parser(const QByteArray& text, std::string file) : file_(std::move(file)) {
    const QList<QByteArray> lines = text.split('\n');
    for (int i = 0; i < lines.size(); ++i) {
      const QString line = QString::fromUtf8(lines[i]).trimmed();
      if (line.isEmpty() || line.startsWith(QLatin1Char('%')) || line.startsWith(QLatin1Char('#')))
        continue;
      if (line.startsWith(QLatin1Char('['))) {
        section_ = line.mid(1, line.indexOf(QLatin1Char(']')) - 1);
        order_.push_back(section_);
        continue;
      }
      entries_[section_].push_back({i + 1, line});
    }
  }

  // `what` quotes the file: shown as text, a damaged file's control bytes escaped.
  Error fail(int line, const std::string& what) const {
    return Error{file_ + ":" + std::to_string(line) + ": " + printableText(what)};
  }
  Error fail(const std::string& what) const { return Error{file_ + ": " + printableText(what)}; }

  struct Entry {
    int line;
    QString text;
  };
  const std::vector<Entry>* section(const QString& name) const {
    const auto it = entries_.find(name);
    return it == entries_.end() ? nullptr : &it->second;
  }
  // key=value of a section, the value's quotes removed; line 0 when absent.
  std::pair<int, QString> value(const QString& section, const QString& key) const {
    if (const auto* s = this->section(section)) {
      for (const Entry& e : *s) {
        const int eq = int(e.text.indexOf(QLatin1Char('=')));
        if (eq > 0 && e.text.left(eq).trimmed() == key) {
          QString v = e.text.mid(eq + 1).trimmed();
          if (v.startsWith(QLatin1Char('\'')) && v.endsWith(QLatin1Char('\'')) && v.size() >= 2)
            v = v.mid(1, v.size() - 2);
          return {e.line, v};
        }
      }
    }
    return {0, QString()};
  }
  static std::optional<std::vector<double>> vector(QString v) {
    v = v.trimmed();
    if (!v.startsWith(QLatin1Char('[')) || !v.endsWith(QLatin1Char(']'))) return std::nullopt;
    std::vector<double> out;
    for (const QString& part :
         v.mid(1, v.size() - 2)
             .split(QRegularExpression(QStringLiteral("[\\s,]+")), Qt::SkipEmptyParts)) {
      bool ok = false;
      out.push_back(part.toDouble(&ok));
      if (!ok) return std::nullopt;
    }
    return out;
  }

 private:
  std::string file_;
  QString section_;
  std::vector<QString> order_;
  std::map<QString, std::vector<Entry>> entries_;
};

}  // namespace

QByteArray fisText(const NarxAnfis& model, const QString& name) {
  const Anfis& a = model.anfis();
  const QStringList names = regressorNames(model.structure());
  QString out;
  out += QStringLiteral("[System]\nName='%1'\nType='sugeno'\nVersion=2.0\n").arg(name);
  out += QStringLiteral("NumInputs=%1\nNumOutputs=1\nNumRules=%2\n")
             .arg(a.inputCount())
             .arg(a.ruleCount());
  out += QStringLiteral(
      "AndMethod='prod'\nOrMethod='probor'\nImpMethod='prod'\nAggMethod='sum'\n"
      "DefuzzMethod='wtaver'\n");
  for (int j = 0; j < a.inputCount(); ++j) {
    const double lo = a.rangeLow()(j), hi = a.rangeHigh()(j);
    out += QStringLiteral("\n[Input%1]\nName='%2'\nRange=[%3 %4]\nNumMFs=%5\n")
               .arg(j + 1)
               .arg(j < names.size() ? names[j] : QStringLiteral("input%1").arg(j + 1))
               .arg(fisNumber(lo), fisNumber(hi))
               .arg(a.memberships()[std::size_t(j)].size());
    for (std::size_t k = 0; k < a.memberships()[std::size_t(j)].size(); ++k) {
      const Membership& m = a.memberships()[std::size_t(j)][k];
      QStringList p;
      for (int i = 0; i < m.parameterCount(); ++i)
        p << fisNumber(m.p[std::size_t(i)]);
      out += QStringLiteral("MF%1='in%2mf%1':'%3',[%4]\n")
                 .arg(k + 1)
                 .arg(j + 1)
                 .arg(QLatin1String(membershipKindName(m.kind)), p.join(QLatin1Char(' ')));
    }
  }
  // The output's range: MATLAB wants one; the rules' constants bound nothing, so a wide one.
  out += QStringLiteral("\n[Output1]\nName='y(k)'\nRange=[-1e+300 1e+300]\nNumMFs=%1\n")
             .arg(a.ruleCount());
  for (int r = 0; r < a.ruleCount(); ++r) {
    QStringList c;
    for (Eigen::Index i = 0; i < a.rules()[std::size_t(r)].consequent.size(); ++i)
      c << fisNumber(a.rules()[std::size_t(r)].consequent(i));
    out +=
        QStringLiteral("MF%1='out1mf%1':'linear',[%2]\n").arg(r + 1).arg(c.join(QLatin1Char(' ')));
  }
  out += QStringLiteral("\n[Rules]\n");
  for (int r = 0; r < a.ruleCount(); ++r) {
    QStringList ante;
    for (int k : a.rules()[std::size_t(r)].mf)
      ante << QString::number(k + 1);
    out += QStringLiteral("%1, %2 (1) : 1\n").arg(ante.join(QLatin1Char(' '))).arg(r + 1);
  }
  return out.toUtf8();
}

Status writeFis(const QString& path, const NarxAnfis& model) {
  return writeFileAtomically(path, fisText(model));
}

Result<NarxAnfis> parseFis(const QByteArray& text, const std::string& fileName) {
  const Parser p(text, fileName);
  if (!p.section(QStringLiteral("System"))) return p.fail("no [System] section: not a .fis file");
  const auto check = [&](const char* key, const char* expected) -> Status {
    const auto [line, v] = p.value(QStringLiteral("System"), QLatin1String(key));
    if (line == 0) return {};  // MATLAB's defaults are these
    if (v.compare(QLatin1String(expected), Qt::CaseInsensitive) != 0)
      return p.fail(line, std::string(key) + " must be '" + expected + "' for an ANFIS, is '" +
                              v.toStdString() + "'");
    return {};
  };
  for (auto [key, expected] :
       {std::pair{"Type", "sugeno"}, {"AndMethod", "prod"}, {"DefuzzMethod", "wtaver"}}) {
    if (Status st = check(key, expected); !st) return Error{st.message()};
  }
  const auto [inLine, inText] = p.value(QStringLiteral("System"), QStringLiteral("NumInputs"));
  bool ok = false;
  const int inputs = inText.toInt(&ok);
  if (!ok || inputs < 1 || inputs > kMaxFisInputs)
    return p.fail(inLine, "NumInputs must be a whole number from 1 to " +
                              std::to_string(kMaxFisInputs) + ", is '" + inText.toStdString() +
                              "'");
  const auto [outLine, outText] = p.value(QStringLiteral("System"), QStringLiteral("NumOutputs"));
  if (outLine != 0 && outText.toInt() != 1) return p.fail(outLine, "NumOutputs must be 1");

  static const QRegularExpression mfRe(
      QStringLiteral("^MF(\\d+)\\s*=\\s*'([^']*)'\\s*:\\s*'([^']*)'\\s*,\\s*(\\[[^\\]]*\\])$"));
  std::vector<std::vector<Membership>> mfs;
  QStringList names;
  Eigen::VectorXd lo(inputs), hi(inputs);
  for (int j = 1; j <= inputs; ++j) {
    const QString section = QStringLiteral("Input%1").arg(j);
    const auto* entries = p.section(section);
    if (!entries) return p.fail("no [" + section.toStdString() + "] section");
    const auto [nameLine, name] = p.value(section, QStringLiteral("Name"));
    // A regressor's lag beyond a model's longest (issue 17: u(k-2147483647) overflowed the
    // lag arithmetic): refused rather than read as a static map's input of that name.
    if (const QRegularExpressionMatch m = regressorPattern().match(name);
        m.hasMatch() && !m.captured(2).isEmpty() &&
        (m.captured(2).size() > 9 || m.captured(2).toInt() > NarxStructure::kMaxLag))
      return p.fail(nameLine, "[" + section.toStdString() + "] Name '" + name.toStdString() +
                                  "': the lag " + m.captured(2).toStdString() +
                                  " is beyond the longest a model has, " +
                                  std::to_string(NarxStructure::kMaxLag));
    names << name;
    const auto [rangeLine, rangeText] = p.value(section, QStringLiteral("Range"));
    const std::optional<std::vector<double>> range = Parser::vector(rangeText);
    if (!range || range->size() != 2 || !((*range)[0] < (*range)[1]))
      return p.fail(rangeLine, section.toStdString() + " Range must be [lo hi] with lo < hi");
    lo(j - 1) = (*range)[0];
    hi(j - 1) = (*range)[1];
    std::vector<Membership> list;
    for (const auto& e : *entries) {
      const QRegularExpressionMatch m = mfRe.match(e.text);
      if (!e.text.startsWith(QLatin1String("MF"))) continue;
      if (!m.hasMatch()) return p.fail(e.line, "expected MFk='name':'type',[params]");
      const std::optional<MembershipKind> kind = parseMembershipKind(m.captured(3).toStdString());
      if (!kind)
        return p.fail(e.line, "membership function type '" + m.captured(3).toStdString() +
                                  "' is not one of gbellmf, gaussmf, trimf, trapmf");
      const std::optional<std::vector<double>> params = Parser::vector(m.captured(4));
      Membership mf{*kind, {}};
      if (!params || int(params->size()) != mf.parameterCount())
        return p.fail(e.line, std::string(membershipKindName(*kind)) + " needs " +
                                  std::to_string(mf.parameterCount()) + " parameters");
      for (int i = 0; i < mf.parameterCount(); ++i)
        mf.p[std::size_t(i)] = (*params)[std::size_t(i)];
      if (std::string err = mf.validate(); !err.empty()) return p.fail(e.line, err);
      if (m.captured(1).toInt() != int(list.size()) + 1)
        return p.fail(e.line, "membership functions must be numbered MF1, MF2, ... in order");
      list.push_back(mf);
    }
    if (list.empty()) return p.fail("[" + section.toStdString() + "] has no membership function");
    mfs.push_back(std::move(list));
  }
  // The output's linear (or constant) MFs: the rules' consequents.
  const auto* outputs = p.section(QStringLiteral("Output1"));
  if (!outputs) return p.fail("no [Output1] section");
  std::vector<Eigen::VectorXd> consequents;
  for (const auto& e : *outputs) {
    if (!e.text.startsWith(QLatin1String("MF"))) continue;
    const QRegularExpressionMatch m = mfRe.match(e.text);
    if (!m.hasMatch()) return p.fail(e.line, "expected MFk='name':'type',[params]");
    const std::optional<std::vector<double>> params = Parser::vector(m.captured(4));
    Eigen::VectorXd c = Eigen::VectorXd::Zero(inputs + 1);
    if (m.captured(3) == QLatin1String("linear")) {
      if (!params || int(params->size()) != inputs + 1)
        return p.fail(e.line, "a linear output MF needs NumInputs + 1 coefficients");
      for (int i = 0; i <= inputs; ++i)
        c(i) = (*params)[std::size_t(i)];
    } else if (m.captured(3) == QLatin1String("constant")) {
      if (!params || params->size() != 1)
        return p.fail(e.line, "a constant output MF needs one value");
      c(inputs) = (*params)[0];
    } else {
      return p.fail(e.line, "output MFs must be 'linear' or 'constant' (a Sugeno system)");
    }
    consequents.push_back(c);
  }
  const auto* ruleLines = p.section(QStringLiteral("Rules"));
  if (!ruleLines || ruleLines->empty()) return p.fail("no rules in [Rules]");
  static const QRegularExpression ruleRe(
      QStringLiteral("^([-\\d\\s]+),\\s*(-?\\d+)\\s*\\(([^)]*)\\)\\s*:\\s*(\\d+)$"));
  std::vector<Anfis::Rule> rules;
  for (const auto& e : *ruleLines) {
    const QRegularExpressionMatch m = ruleRe.match(e.text);
    if (!m.hasMatch()) return p.fail(e.line, "expected a rule 'i1 i2 ..., o (w) : c'");
    const QStringList ante = m.captured(1).split(QLatin1Char(' '), Qt::SkipEmptyParts);
    if (ante.size() != inputs)
      return p.fail(e.line, "the rule must name one membership function per input");
    Anfis::Rule rule;
    for (int j = 0; j < inputs; ++j) {
      const int k = ante[j].toInt();
      if (k <= 0) return p.fail(e.line, "don't-care (0) and negated antecedents are not supported");
      rule.mf.push_back(k - 1);
    }
    const int out = m.captured(2).toInt();
    if (out < 1 || out > int(consequents.size()))
      return p.fail(e.line, "the rule names output MF " + std::to_string(out) + " of " +
                                std::to_string(consequents.size()));
    if (m.captured(3).trimmed().toDouble() != 1.0)
      return p.fail(e.line, "rule weights other than 1 are not supported");
    if (m.captured(4).toInt() != 1) return p.fail(e.line, "only AND rules (: 1) are supported");
    rule.consequent = consequents[std::size_t(out - 1)];
    rules.push_back(std::move(rule));
  }
  Result<Anfis> anfis = Anfis::fromParts(std::move(mfs), std::move(rules));
  if (!anfis) return p.fail(anfis.message());
  if (Status st = anfis->setRanges(lo, hi); !st) return p.fail(st.message());
  NarxStructure s{0, 1, 0, inputs};
  if (std::optional<NarxStructure> named = structureFromNames(names)) s = *named;
  Result<NarxAnfis> model = NarxAnfis::create(s, std::move(anfis).value());
  if (!model) return p.fail(model.message());
  return model;
}

Result<NarxAnfis> readFis(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    return Error{path.toStdString() + ": cannot be read: " + file.errorString().toStdString()};
  return parseFis(file.readAll(), path.toStdString());
}

}  // namespace airmotor
