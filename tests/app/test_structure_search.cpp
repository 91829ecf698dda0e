// Training dock > Search...: the structure search off the GUI thread, its table filled as the
// candidates finish, the selected model one click from the dock's list (issue 18, item 6).
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableWidget>
#include <QtTest>
#include <cmath>
#include <limits>

#include "docks/structure_search_dialog.h"
#include "docks/training_dock.h"
#include "simulator_record.h"

Q_DECLARE_METATYPE(airmotor::SearchOptions)

using namespace airmotor;
using airmotor::test::simulatorRecord;

namespace {

using Dialog = StructureSearchDialog;

QPushButton* button(QWidget* parent, const QString& text) {
  for (QPushButton* b : parent->findChildren<QPushButton*>())
    if (b->text() == text) return b;
  return nullptr;
}

double cell(const QTableWidget* table, int row, Dialog::Column column) {
  return table->item(row, column)->data(Qt::UserRole).toDouble();
}

// The row of the table that shows candidate `index`.
int rowOf(const QTableWidget* table, int index) {
  for (int row = 0; row < table->rowCount(); ++row)
    if (int(cell(table, row, Dialog::Index)) == index) return row;
  return -1;
}

SearchOptions grid(std::vector<int> ny, std::vector<int> nu, std::vector<int> hidden = {}) {
  SearchOptions g;
  g.ny = std::move(ny);
  g.nu = std::move(nu);
  g.nk = {1};
  g.hidden = std::move(hidden);
  return g;
}

}  // namespace

class TestStructureSearch : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  // The button opens the dialog; it needs a data set and is off while the dock trains.
  void theButtonOpensTheDialog() {
    TrainingDock dock;
    QPushButton* open = button(&dock, "Search...");
    QVERIFY(open);
    QVERIFY(!open->isEnabled());
    dock.setData(simulatorRecord(), "sim.csv");
    QVERIFY(open->isEnabled());
    QTest::mouseClick(open, Qt::LeftButton);
    QVERIFY(dock.searchDialog()->isVisible());
    QVERIFY(!dock.searchDialog()->isModal());
  }

  void searchesAndAddsTheSelectedModel_data() {
    QTest::addColumn<int>("model");
    QTest::addColumn<SearchOptions>("grid");
    QTest::addColumn<int>("epochs");
    QTest::newRow("arx ny 1..2 nu 1..2") << int(ModelKind::Arx) << grid({1, 2}, {1, 2}) << 0;
    QTest::newRow("mlp ny 1..2 nu 1..2 hidden 2,4")
        << int(ModelKind::Mlp) << grid({1, 2}, {1, 2}, {2, 4}) << 8;
  }

  // Every candidate gets a row, the starred one is the least held-out free-run MSE of those that
  // do not diverge on the estimation record, and one
  // click adds exactly its model to the dock, tested on the dock's test part.
  void searchesAndAddsTheSelectedModel() {
    QFETCH(int, model);
    QFETCH(SearchOptions, grid);
    QFETCH(int, epochs);
    TrainingDock dock;
    dock.setData(simulatorRecord(), "sim.csv");
    FitOptions o;
    o.model = ModelKind(model);
    o.hidden = {3};
    if (epochs > 0) o.epochs = epochs;
    dock.setOptions(o);
    dock.setHoldout(0.2);
    Dialog* dialog = dock.searchDialog();
    dialog->show();
    dialog->setGrid(grid);
    QCOMPARE(dialog->findChild<QLineEdit*>("hiddenSizes")->isEnabled(), o.model == ModelKind::Mlp);
    Result<SearchOptions> options = dialog->searchOptions();
    QVERIFY2(options.ok(), options.ok() ? "" : options.message().c_str());
    QCOMPARE(options->fit.holdout, 0.2);  // also for ARX, which the dock trains without
    // An MLP search hands back the mean of its 5 best; another model, the best alone.
    const bool mlp = o.model == ModelKind::Mlp;
    QCOMPARE(dialog->findChild<QSpinBox*>("combineBest")->isEnabled(), mlp);
    QCOMPARE(options->combine, mlp ? kDefaultSearchCombine : 1);
    const int total = int(searchCandidates(*options).size());
    QCOMPARE(total, o.model == ModelKind::Mlp ? 8 : 4);
    QCOMPARE(dialog->findChild<QProgressBar*>()->maximum(), total);  // "0 of 8" before the search

    QSignalSpy finished(dialog, &Dialog::searchFinished);
    QTest::mouseClick(button(dialog, "Search"), Qt::LeftButton);
    QVERIFY2(dialog->isSearching(), qPrintable(dialog->statusText()));
    QVERIFY(finished.wait(120000));
    QCOMPARE(finished.front().front().toBool(), true);
    QVERIFY(!dialog->isSearching());

    const QTableWidget* table = dialog->table();
    QCOMPARE(table->rowCount(), total);
    QCOMPARE(dialog->findChild<QProgressBar*>()->value(), total);
    QVERIFY(dialog->result().has_value());
    const SearchResult& result = *dialog->result();
    QVERIFY(!result.cancelled);
    int least = -1;
    double leastMse = std::numeric_limits<double>::infinity();
    // Of the rows with nothing in the Error column: fitted, and its free run stays in range on
    // the estimation record.
    for (int row = 0; row < table->rowCount(); ++row) {
      const double mse = cell(table, row, Dialog::EstimationMpo);
      const bool eligible = table->item(row, Dialog::ErrorText)->text().isEmpty();
      QCOMPARE(eligible, selectable(result.candidates[std::size_t(cell(table, row, Dialog::Index))],
                                    SearchScore::Estimation));
      if (eligible && std::isfinite(mse) && mse < leastMse) {
        leastMse = mse;
        least = int(cell(table, row, Dialog::Index));
      }
    }
    QCOMPARE(result.selected, least);
    const int selectedRow = rowOf(table, result.selected);
    QVERIFY(table->item(selectedRow, Dialog::Index)->text().contains(QStringLiteral("★")));
    QVERIFY(table->item(selectedRow, Dialog::EstimationMpo)->font().bold());
    for (int row = 0; row < table->rowCount(); ++row)
      if (row != selectedRow) QVERIFY(!table->item(row, Dialog::Index)->font().bold());
    QCOMPARE(Eigen::Index(cell(table, selectedRow, Dialog::Parameters)),
             result.candidates[std::size_t(result.selected)].parameters);
    // The MLP's model: the mean of the best and the next best, these marked with a plus.
    QCOMPARE(result.combined.empty(), !mlp);
    for (std::size_t k = 1; k < result.combined.size(); ++k)
      QVERIFY(table->item(rowOf(table, result.combined[k]), Dialog::Index)->text().startsWith("+"));
    if (mlp) QCOMPARE(result.combined.front(), result.selected);
    const double parameters =
        double(mlp ? result.combination.parameters
                   : result.candidates[std::size_t(result.selected)].parameters);

    QSignalSpy added(&dock, &TrainingDock::modelAdded);
    QPushButton* add = button(dialog, mlp ? QStringLiteral("Add the mean (★, +) to models")
                                          : QStringLiteral("Add selected (★) to models"));
    QVERIFY(add && add->isEnabled());
    QTest::mouseClick(add, Qt::LeftButton);
    QCOMPARE(added.count(), 1);
    QCOMPARE(int(dock.models().size()), 1);
    const TrainingDock::TrainedModel& m = dock.models().front();
    QCOMPARE(double(m.model->parameterCount()), parameters);
    QVERIFY2(m.name.startsWith(mlp ? "search: mlp mean of" : "search: arx ny"), qPrintable(m.name));
    // Its test MSE is the one-step-ahead error on the dock's test part, as train() reports.
    const Result<RecordSplit> parts = dock.dataParts();
    QVERIFY(parts.ok());
    QCOMPARE(parts->test.size(), std::size_t(1));
    const TimeSeries& test = parts->test.front();
    const double testMse =
        predictionMse(test.y(), m.model->predictOsa(test), m.model->structure().maxLag());
    QCOMPARE(m.testMse, testMse);
    QVERIFY(!add->isEnabled());  // one model per search
    QVERIFY(!dialog->addSelectedToModels());
    QCOMPARE(int(dock.models().size()), 1);
  }

  // Cancel during a long search ends it after the fits running, the rows done so far kept.
  void cancelEndsTheSearchKeepingTheRows() {
    TrainingDock dock;
    dock.setData(simulatorRecord(), "sim.csv");
    FitOptions o;
    o.epochs = 100;
    o.holdout = 0.2;
    dock.setOptions(o);
    Dialog* dialog = dock.searchDialog();
    dialog->show();
    dialog->setGrid(grid({0, 8}, {1, 8}, {4, 8, 16, 32}));
    const Result<SearchOptions> options = dialog->searchOptions();
    QVERIFY2(options.ok(), options.ok() ? "" : options.message().c_str());
    const int total = int(searchCandidates(*options).size());
    QCOMPARE(total, 9 * 8 * 4);
    QSignalSpy finished(dialog, &Dialog::searchFinished);
    QVERIFY2(dialog->search(), qPrintable(dialog->statusText()));
    QTRY_VERIFY_WITH_TIMEOUT(dialog->table()->rowCount() >= 1, 60000);
    QTest::mouseClick(button(dialog, "Cancel"), Qt::LeftButton);
    const int rowsAtCancel = dialog->table()->rowCount();
    QVERIFY(finished.wait(5000));
    QVERIFY(!dialog->isSearching());
    QVERIFY(dialog->table()->rowCount() >= rowsAtCancel);
    QVERIFY(dialog->table()->rowCount() < total);
    if (finished.front().front().toBool()) QVERIFY(dialog->result()->cancelled);
    QVERIFY2(dialog->statusText().contains("cancelled"), qPrintable(dialog->statusText()));
  }

  // Closing the dialog while it searches cancels the search and waits for it.
  void closingCancels() {
    TrainingDock dock;
    dock.setData(simulatorRecord(), "sim.csv");
    FitOptions o;
    o.epochs = 100000;
    o.holdout = 0.2;
    dock.setOptions(o);
    Dialog* dialog = dock.searchDialog();
    dialog->show();
    dialog->setGrid(grid({1, 4}, {1, 4}, {15}));
    QSignalSpy finished(dialog, &Dialog::searchFinished);
    QVERIFY2(dialog->search(), qPrintable(dialog->statusText()));
    dialog->close();
    QVERIFY(!dialog->isSearching());
    QVERIFY(!dialog->isVisible());
    QCOMPARE(finished.count(), 1);
  }

  void refusesBadHiddenSizes() {
    TrainingDock dock;
    dock.setData(simulatorRecord(), "sim.csv");
    Dialog* dialog = dock.searchDialog();
    dialog->findChild<QLineEdit*>("hiddenSizes")->setText("5,x");
    QVERIFY(!dialog->search());
    QVERIFY2(dialog->statusText().contains("Hidden sizes"), qPrintable(dialog->statusText()));
    QVERIFY(!dialog->isSearching());
  }
};

QTEST_MAIN(TestStructureSearch)
#include "test_structure_search.moc"
