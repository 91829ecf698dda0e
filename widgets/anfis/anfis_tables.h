#pragma once
// An ANFIS model's parameters as tables: its membership functions (editable) and its rules with
// their consequents (issue 20: out of the ANFIS dock).

#include <QString>
#include <QTabWidget>
#include <string>
#include <vector>

#include "model/anfis.h"

class QPlainTextEdit;
class QTableWidget;

namespace airmotor {

/// Three tabs: "Membership functions", one row per MF (input, number and kind, then its
/// parameters p1..p4 in MATLAB's order, each cell's tooltip naming it, which the user may type
/// into), "Rules", one row per rule (each input's MF, then the consequent's coefficient of each
/// input and the constant r), and "Rules as text" ("If y(k-1) is MF1 and ... then y(k) = ...",
/// as MATLAB's showrule). Both tables save as CSV from
/// their context menu. A typed parameter is only reported (parameterTyped()); the owner decides
/// whether it is valid and shows the model again with setAnfis().
class AnfisTables : public QTabWidget {
  Q_OBJECT

 public:
  explicit AnfisTables(QWidget* parent = nullptr);

  /// Shows `anfis`'s MFs and rules, or empty tables for null (not kept: a copy of what is
  /// shown), its inputs named `inputNames` ("y(k-1)", ...; "1", "2", ... when there are too
  /// few) and its output `output`. Emits no parameterTyped().
  void setAnfis(const Anfis* anfis, const std::vector<std::string>& inputNames = {},
                const std::string& output = "y");
  /// The rules as sentences (Anfis::ruleTexts), one per line: the third tab.
  QString rulesText() const;
  /// The table of the membership functions (owned by this widget).
  QTableWidget* membershipTable() const { return memberships_; }
  /// The table of the rules (owned by this widget; read only).
  QTableWidget* ruleTable() const { return rules_; }

 signals:
  /// The user typed `text` into parameter `parameter` (0 = p1) of MF `mf` of input `input`.
  void parameterTyped(int input, int mf, int parameter, const QString& text);

 private:
  void cellEdited(int row, int column);

  QTableWidget* memberships_;
  QTableWidget* rules_;
  QPlainTextEdit* text_;
  std::vector<int> mfCounts_;  ///< MFs per input, as shown
  bool filling_ = false;
};

}  // namespace airmotor
