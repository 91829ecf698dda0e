#pragma once

#include <QString>
#include <QStringList>
#include <QWidget>
#include <vector>

class QTableWidget;
class QLabel;

namespace airmotor {

/// The project's data sets at a glance (issue 23, item 2, as the System Identification app's
/// data board): one row per data set with its samples, sample time, length, channels and role --
/// *estimation* (the data set on display, which the Training, Validation and ANFIS docks use),
/// *estimation, too* (more runs of the same experiment set, which the Training dock and its
/// search estimate on with it, each from its own initial conditions: issue 22, item 2), *test*
/// (the Training dock's test data instead of the rest of the estimation records) or none.
/// A name is renamed by editing it in place. The board shows and asks; its owner holds the data
/// sets, answers the requests and calls setRows() again with the outcome (a refused rename
/// comes back with the old name).
class DataBoard : public QWidget {
  Q_OBJECT

 public:
  struct Row {
    QString name;
    long long samples = 0;
    double ts = 0.0;
    QString inputs;   ///< channel labels, comma-separated
    QString outputs;  ///< the same
    bool complete = true;
  };

  explicit DataBoard(QWidget* parent = nullptr);

  /// Shows `rows`; `estimation` and `test` name the data sets in those roles ("" for none),
  /// `more` those estimating too.
  void setRows(std::vector<Row> rows, const QString& estimation, const QString& test,
               const QStringList& more = {});
  int rowCount() const;
  QString nameAt(int row) const;
  /// "estimation", "more" (estimation, too), "test" or "" (no role).
  QString roleAt(int row) const;
  /// Sets row `row`'s role as the user would with its Role box (the requests follow).
  void chooseRole(int row, const QString& role);
  /// Renames row `row` as the user would by editing its name.
  void editName(int row, const QString& name);
  QTableWidget* table() const { return table_; }

 signals:
  /// Make `name` the data set on display and the estimation data.
  void showRequested(const QString& name);
  /// Use `name` as the test data ("" for the rest of the estimation record again).
  void testRequested(const QString& name);
  /// Let `name` estimate with the data set on display (`on`), or no longer.
  void moreRequested(const QString& name, bool on);
  void renameRequested(const QString& from, const QString& to);

 private:
  void nameEdited(int row, int column);

  QTableWidget* table_;
  QLabel* hint_;
  std::vector<Row> rows_;
  QString estimation_, test_;
  QStringList more_;
  bool filling_ = false;  // setRows() is writing the cells: edits are not requests
};

}  // namespace airmotor
