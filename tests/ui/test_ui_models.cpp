// The workbench's item models and document, without windows:
// QAbstractItemModelTester checks the Qt model contracts, QSignalSpy the signals.

#include <QAbstractItemModelTester>
#include <QSignalSpy>
#include <QtTest>
#include <cmath>

#include "document/model_document.h"
#include "fis/evaluator.h"
#include "fis/paper_model.h"
#include "models/rule_table_model.h"
#include "models/surface_grid.h"
#include "models/table4_model.h"
#include "models/term_table_model.h"

using namespace stepfis;
using namespace stepfis::ui;

class TestUiModels : public QObject {
  Q_OBJECT

 private slots:
  void termTableModelPassesTheTesterAndEditsTheDocument() {
    ModelDocument doc;
    doc.reset(fis::paperTargetSubjectModel(), {}, false);
    TermTableModel model(&doc, 1);  // strength: 7 triangles
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QCOMPARE(model.rowCount(), 7);
    QCOMPARE(model.columnCount(), static_cast<int>(TermTableModel::ColumnCount));
    QCOMPARE(model.index(0, TermTableModel::Name).data().toString(), QStringLiteral("VW"));
    // Triangles have no d.
    QVERIFY(!model.index(0, TermTableModel::ParamD).data().isValid());
    QVERIFY(!(model.flags(model.index(0, TermTableModel::ParamD)) & Qt::ItemIsEditable));

    QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);
    QSignalSpy modified(&doc, &ModelDocument::modifiedChanged);
    const double before = doc.engine().inputs[1].terms[3].params[1];
    QVERIFY(model.setData(model.index(3, TermTableModel::ParamB), 14.25));
    QCOMPARE(doc.engine().inputs[1].terms[3].params[1], 14.25);
    QCOMPARE(model.index(3, TermTableModel::ParamB).data(Qt::EditRole).toDouble(), 14.25);
    QVERIFY(changed.count() >= 1);
    QCOMPARE(modified.count(), 1);
    QVERIFY(modified.at(0).at(0).toBool());
    QVERIFY(doc.isModified());

    QVERIFY(model.setData(model.index(3, TermTableModel::Name), QStringLiteral("Medium")));
    QCOMPARE(doc.engine().inputs[1].terms[3].name, std::string("Medium"));
    QVERIFY(!model.setData(model.index(3, TermTableModel::Name), QStringLiteral("   ")));  // empty names refused
    QVERIFY(!model.setData(model.index(3, TermTableModel::ParamA), QStringLiteral("not a number")));

    doc.undoStack()->undo();
    doc.undoStack()->undo();
    QCOMPARE(doc.engine().inputs[1].terms[3].params[1], before);
    QCOMPARE(doc.engine(), fis::paperTargetSubjectModel());
    QVERIFY(!doc.isModified());
  }

  void ruleTableModelShowsAWeightedTableAndKeepsTheWeights() {
    // A model tuned with free rule weights (stepfis tune --free-weights) is still a table.
    fis::Engine weighted = fis::paperTargetSubjectModel();
    for (std::size_t i = 0; i < weighted.rules.size(); ++i) weighted.rules[i].weight = 0.5 + 0.01 * static_cast<double>(i);
    ModelDocument doc;
    doc.reset(weighted, {}, false);
    RuleTableModel model(&doc);
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QVERIFY(model.isTable());
    const fis::Rule& r = weighted.rules[9];
    const QModelIndex cell = model.index(r.antecedents[0].term, r.antecedents[1].term);
    QCOMPARE(cell.data(RuleTableModel::WeightRole).toDouble(), r.weight);
    QVERIFY2(cell.data().toString().contains(QStringLiteral("0.59")), qPrintable(cell.data().toString()));
    QVERIFY(cell.data(Qt::ToolTipRole).toString().contains(QStringLiteral("Weight 0.590")));
    // A new consequent keeps the cell's weight, and every other rule keeps its own and its place.
    const int other = (r.outputTerm + 1) % weighted.output.termCount();
    QVERIFY(model.setData(cell, other));
    QCOMPARE(doc.engine().rules.size(), weighted.rules.size());
    for (std::size_t i = 0; i < weighted.rules.size(); ++i) {
      QCOMPARE(doc.engine().rules[i].weight, weighted.rules[i].weight);
      QCOMPARE(doc.engine().rules[i].outputTerm, i == 9 ? other : weighted.rules[i].outputTerm);
    }
    // Removing the rule and adding it back: weight 1 for the new one, the rest untouched.
    QVERIFY(model.setData(cell, fis::kNoRule));
    QCOMPARE(doc.engine().rules.size(), weighted.rules.size() - 1);
    QVERIFY(model.setData(cell, r.outputTerm));
    QCOMPARE(doc.engine().rules.back().weight, 1.0);
    QCOMPARE(cell.data(RuleTableModel::WeightRole).toDouble(), 1.0);
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    QVERIFY(doc.engine() == weighted);
  }

  void ruleTableModelPassesTheTesterAndFlagsCells() {
    ModelDocument doc;
    doc.reset(fis::paperTargetSubjectModel(), {}, false);
    RuleTableModel model(&doc);
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QVERIFY(model.isTable());
    QCOMPARE(model.rowCount(), 5);
    QCOMPARE(model.columnCount(), 7);
    QCOMPARE(model.headerData(0, Qt::Vertical).toString(), QStringLiteral("VL"));
    QCOMPARE(model.headerData(6, Qt::Horizontal).toString(), QStringLiteral("VS"));
    // The paper design: out = clamp(s + 2 - f, 0, 6).
    QCOMPARE(model.index(0, 0).data(RuleTableModel::OutputTermRole).toInt(), 2);
    QCOMPARE(model.index(0, 0).data().toString(), QStringLiteral("MS"));
    for (int r = 0; r < 5; ++r)
      for (int c = 0; c < 7; ++c) {
        QVERIFY(!model.index(r, c).data(RuleTableModel::MonotonicityViolationRole).toBool());
        QVERIFY(!model.index(r, c).data(RuleTableModel::NoRuleFiresRole).toBool());
      }

    QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);
    // Row 2 reads VS S MS M ML L VL; putting VS (0) at (2, 3) makes the step
    // shorter to the right of (2, 2) and longer below (2, 3).
    QVERIFY(model.setData(model.index(2, 3), 0));
    QCOMPARE(doc.ruleTable()->at(2, 3), 0);
    QVERIFY(changed.count() >= 1);
    QVERIFY(model.index(2, 2).data(RuleTableModel::MonotonicityViolationRole).toBool());  // its right neighbour fell
    QVERIFY(model.index(2, 3).data(RuleTableModel::MonotonicityViolationRole).toBool());  // (3, 3) below is longer
    QVERIFY(!model.index(1, 3).data(RuleTableModel::MonotonicityViolationRole).toBool());
    // By name, case-insensitive.
    QVERIFY(model.setData(model.index(2, 3), QStringLiteral("ml")));
    QCOMPARE(doc.ruleTable()->at(2, 3), 4);
    QVERIFY(!model.setData(model.index(2, 3), QStringLiteral("nonsense")));
    QVERIFY(!model.setData(model.index(2, 3), 7));
    // No rule: the cell's region fires nothing (a Ruspini partition has only this rule at its peaks).
    QVERIFY(model.setData(model.index(2, 3), fis::kNoRule));
    QCOMPARE(doc.ruleTable()->at(2, 3), fis::kNoRule);
    QCOMPARE(doc.engine().rules.size(), std::size_t{34});
    QCOMPARE(model.index(2, 3).data().toString(), QStringLiteral("-"));
    QVERIFY(model.index(2, 3).data(RuleTableModel::NoRuleFiresRole).toBool());
    QVERIFY(!model.index(0, 0).data(RuleTableModel::NoRuleFiresRole).toBool());
    QCOMPARE(doc.undoStack()->count(), 3);
  }

  void aDragIsOneUndoStep() {
    ModelDocument doc;
    doc.reset(fis::paperTargetSubjectModel(), {}, false);
    const auto start = doc.engine().inputs[0].terms[2].params;
    auto p = start;
    for (int k = 1; k <= 10; ++k) {
      p[1] = start[1] + 0.02 * k;
      doc.setTermParams(0, 2, p, 4242);
    }
    QCOMPARE(doc.undoStack()->count(), 1);
    QCOMPARE(doc.engine().inputs[0].terms[2].params, p);
    doc.setTermParams(0, 2, start, 4243);  // another drag: another step
    QCOMPARE(doc.undoStack()->count(), 2);
    doc.undoStack()->undo();
    QCOMPARE(doc.engine().inputs[0].terms[2].params, p);
    doc.undoStack()->undo();
    QCOMPARE(doc.engine().inputs[0].terms[2].params, start);
    doc.setTermParams(0, 2, start, 0);  // no change: no step
    QCOMPARE(doc.undoStack()->count(), 2);
  }

  void invalidModelsAreNotEvaluated() {
    ModelDocument doc;
    fis::Engine e = fis::paperTargetSubjectModel();
    e.inputs[0].terms[1].params = {1.5, 1.0, 2.0, 0.0};  // a > b
    QSignalSpy changed(&doc, &ModelDocument::modelChanged);
    doc.reset(e, {}, false);
    QCOMPARE(changed.count(), 1);
    QVERIFY(!doc.validation().ok());
    QVERIFY(!doc.canEvaluate());
    QVERIFY(std::isnan(doc.stepLength(1.0, 10.0)));
    QVERIFY(!computeSurface(doc.engine(), 41).valid());
  }

  void surfaceGridMatchesTheEvaluator() {
    const fis::Engine e = fis::paperTargetSubjectModel();
    const SurfaceGrid g = computeSurface(e, 41);
    QVERIFY(g.valid());
    QCOMPARE(g.z.size(), std::size_t{41 * 41});
    fis::Evaluator ev(e);
    for (int i : {0, 7, 23, 40})
      for (int j : {0, 11, 20, 40}) QCOMPARE(g.at(i, j), ev.stepLength(g.x(i), g.y(j)));
    QCOMPARE(g.x(40), 3.0);
    QCOMPARE(g.y(0), 2.0);
    for (char c : g.noRule) QCOMPARE(c, char{0});
  }

  // The Table 4 view's last column: where each trial lies against the model's tuning walks.
  void table4ModelShowsWhereEachTrialLiesAgainstTheTuningWalks() {
    tuning::Table4Report report;
    tuning::ReportRow on, between, none;
    on.trial = "validation-61cm-1";
    on.coverage = tuning::WalkCoverage{tuning::CoverageKind::OnLength, 1.72, 10.4, 59.6, 0.0, 0.0, 0.7, 47};
    between.trial = "free-course-1";
    between.coverage = tuning::WalkCoverage{tuning::CoverageKind::BetweenLengths, 1.79, 13.6, 59.6, 89.7, 0.38, 2.5, 170};
    none.trial = "untold";
    report.rows = {on, between, none};
    Table4Model model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    model.setReport(report);
    QCOMPARE(model.headerData(Table4Model::Coverage, Qt::Horizontal).toString(), QStringLiteral("Tuning\nwalks"));
    QCOMPARE(model.index(0, Table4Model::Coverage).data().toString(), QStringLiteral("on 60 cm"));
    QCOMPARE(model.index(1, Table4Model::Coverage).data().toString(), QStringLiteral("60-90 cm (38 %)"));
    QVERIFY(model.index(1, Table4Model::Coverage).data(Qt::ToolTipRole).toString().contains(QStringLiteral("interpolation")));
    QVERIFY(model.index(1, Table4Model::Coverage).data(Qt::ForegroundRole).isValid());   // marked
    QVERIFY(!model.index(0, Table4Model::Coverage).data(Qt::ForegroundRole).isValid());  // on a length: plain
    QCOMPARE(model.index(2, Table4Model::Coverage).data().toString(), QStringLiteral("-"));
    QVERIFY(!model.index(3, Table4Model::Coverage).data().isValid());  // the total row
  }
};

QTEST_MAIN(TestUiModels)
#include "test_ui_models.moc"
