// SPDX-License-Identifier: Apache-2.0
// The Shear test view driven through the real widgets: bundled RST-01 exports opened through
// the main window show, row by row, the values `powdertwin shear analyze --json` prints for the
// same files; the repeats tab shows its mean ± std; a broken export gives an error dialog with
// the file, line and column.
#include <gtest/gtest.h>

#include <QFile>
#include <QTableWidget>

#include <cmath>
#include <memory>

#include "GuiTestSupport.h"
#include "gui/app/BackgroundTask.h"
#include "gui/app/ChartPanel.h"
#include "gui/app/MainWindow.h"
#include "gui/app/Quantity.h"
#include "gui/app/ShearView.h"
#include "gui/app/TableExport.h"

namespace powdertwin::gui {
namespace {

using testing::app;
using testing::findErrorDialog;
using testing::runCli;
using testing::saveScreenshot;
using testing::sourcePath;
using testing::waitUntil;

QStringList bundledExports() {
  QStringList files;
  for (const char* name : {"nmc622-old_03kPa_r1.txt", "nmc622-old_03kPa_r2.txt", "nmc622-old_03kPa_r3.csv",
                           "nmc622-old_08kPa_r1.txt", "nmc622-old_08kPa_r2.txt", "nmc622-old_08kPa_r3.csv",
                           "nmc622-new_03kPa_r1.txt", "nmc622-new_03kPa_r2.txt", "nmc622-new_08kPa_r1.txt",
                           "nmc622-new_08kPa_r2.txt"})
    files << sourcePath(QStringLiteral("data/shear/") + name);
  return files;
}

int column(const QTableWidget& table, const QString& header) {
  for (int c = 0; c < table.columnCount(); ++c)
    if (table.horizontalHeaderItem(c)->text() == header) return c;
  ADD_FAILURE() << "no column " << header.toStdString();
  return 0;
}

QString kpa(const nlohmann::json& v, int decimals) { return formatQuantity(v.get<double>() / 1e3, "kPa", decimals); }

TEST(ShearView, ShowsTheValuesOfTheCliForTheBundledExports) {
  app();
  const QStringList files = bundledExports();
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->resize(1400, 900);
  window->show();
  window->openPaths(files);
  ASSERT_TRUE(waitUntil([&] { return !window->task().isRunning(); }));
  ASSERT_EQ(findErrorDialog(), nullptr) << findErrorDialog()->informativeText().toStdString();
  auto* view = qobject_cast<ShearView*>(window->view("shear"));
  ASSERT_NE(view, nullptr);
  ASSERT_EQ(view->openFilesList(), files);

  QStringList args{"shear", "analyze"};
  args << files << "--json";
  const testing::CliResult cli = runCli(args);
  ASSERT_EQ(cli.exitCode, 0) << cli.err;
  const nlohmann::json json = nlohmann::json::parse(cli.out);
  const auto& loci = json["loci"];

  auto* table = view->findChild<QTableWidget*>("shearResults");
  ASSERT_NE(table, nullptr);
  ASSERT_EQ(table->rowCount(), static_cast<int>(loci.size()));
  const int cSigma1 = column(*table, "σ1"), cSigma2 = column(*table, "σ2"), cSigmaC = column(*table, "σc"),
            cFfc = column(*table, "ffc"), cClass = column(*table, "class"), cPhiE = column(*table, "φe"),
            cPhiLin = column(*table, "φlin"), cPhiSf = column(*table, "φsf"), cTauC = column(*table, "τc"),
            cSigmaPre = column(*table, "σpre");
  for (int row = 0; row < table->rowCount(); ++row) {
    const auto& l = loci[static_cast<std::size_t>(row)];
    SCOPED_TRACE(l["file"].get<std::string>());
    EXPECT_EQ(table->item(row, 0)->text(), QFileInfo(QString::fromStdString(l["file"].get<std::string>())).fileName());
    EXPECT_EQ(table->item(row, cSigmaPre)->text(), kpa(l["sigma_pre"], 2));
    EXPECT_EQ(table->item(row, cSigma1)->text(), kpa(l["sigma1"], 2));
    EXPECT_EQ(table->item(row, cSigma2)->text(), kpa(l["sigma2"], 2));
    EXPECT_EQ(table->item(row, cSigmaC)->text(), kpa(l["sigma_c"], 3));
    EXPECT_EQ(table->item(row, cFfc)->text(), formatQuantity(l["ffc"].get<double>(), "", 2));
    EXPECT_EQ(table->item(row, cClass)->text(), QString::fromStdString(l["ffc_class"].get<std::string>()));
    EXPECT_EQ(table->item(row, cPhiE)->text(), formatAngle(l["phi_e_deg"].get<double>(), 2));
    EXPECT_EQ(table->item(row, cPhiLin)->text(), formatAngle(l["phi_lin_deg"].get<double>(), 2));
    EXPECT_EQ(table->item(row, cPhiSf)->text(), formatAngle(l["phi_sf_deg"].get<double>(), 2));
    EXPECT_EQ(table->item(row, cTauC)->text(), kpa(l["tau_c"], 3));
    // The unrounded value behind the text is the CLI's number.
    EXPECT_NEAR(table->item(row, cSigma1)->data(Qt::UserRole).toDouble(), l["sigma1"].get<double>() / 1e3, 1e-9);
  }
  // The charts of the selected test exist.
  view->selectLocus(0);
  for (ChartPanel* chart : view->charts()) EXPECT_TRUE(chart->hasChart()) << chart->name().toStdString();
  saveScreenshot(*window, "shear_view_locus");

  // Repeats: mean ± std per sample and pre-shear level, as the CLI's "repeats".
  view->showRepeats(true);
  auto* repeats = view->findChild<QTableWidget*>("shearRepeats");
  ASSERT_EQ(repeats->rowCount(), static_cast<int>(json["repeats"].size()));
  const int rSigma1 = column(*repeats, "σ1"), rFfc = column(*repeats, "ffc"), rMuS = column(*repeats, "μs");
  for (int row = 0; row < repeats->rowCount(); ++row) {
    const auto& r = json["repeats"][static_cast<std::size_t>(row)];
    EXPECT_EQ(repeats->item(row, 0)->text(), QString::fromStdString(r["sample"].get<std::string>()));
    EXPECT_EQ(repeats->item(row, 2)->text(), QString::number(r["n"].get<int>()));
    const auto cell = [&](int c) { return repeats->item(row, c)->data(Qt::UserRole).toList(); };
    EXPECT_NEAR(cell(rSigma1).at(0).toDouble(), r["sigma1"]["mean"].get<double>() / 1e3, 1e-9);
    EXPECT_NEAR(cell(rFfc).at(0).toDouble(), r["ffc"]["mean"].get<double>(), 1e-9);
    EXPECT_NEAR(cell(rMuS).at(0).toDouble(), r["mu_static"]["mean"].get<double>(), 1e-9);
    if (r["n"].get<int>() > 1) {
      EXPECT_NEAR(cell(rFfc).at(1).toDouble(), r["ffc"]["std"].get<double>(), 1e-9);
      EXPECT_TRUE(repeats->item(row, rFfc)->text().contains(" ± "));
    }
  }
  saveScreenshot(*window, "shear_view_repeats");

  // Exports: 4 plots x (PNG, SVG) + 2 tables; the results CSV has one line per locus.
  testing::TestDir out;
  const QStringList written = window->exportCurrentView(out.path());
  EXPECT_EQ(written.size(), 4 * 2 + 2);
  QFile csv(QDir(out.path()).filePath("shear_results.csv"));
  ASSERT_TRUE(csv.open(QIODevice::ReadOnly));
  const QStringList lines = QString::fromUtf8(csv.readAll()).split('\n', Qt::SkipEmptyParts);
  EXPECT_EQ(lines.size(), table->rowCount() + 1);
  EXPECT_TRUE(lines.front().contains("σ1 [kPa]"));
}

TEST(ShearView, ABrokenExportNamesFileLineAndColumn) {
  app();
  testing::TestDir dir;
  QFile source(sourcePath("data/shear/nmc622-new_03kPa_r1.txt"));
  ASSERT_TRUE(source.open(QIODevice::ReadOnly));
  QList<QByteArray> lines = source.readAll().split('\n');
  ASSERT_GT(lines.size(), 40);
  lines[29] = "21.00;7.20020;abc;11.6543";  // line 30: text where the shear force belongs
  const QString broken = dir.filePath("broken_export.txt");
  QFile out(broken);
  ASSERT_TRUE(out.open(QIODevice::WriteOnly));
  out.write(lines.join('\n'));
  out.close();

  const testing::CliResult cli = runCli({"shear", "analyze", broken, "--json"});
  EXPECT_EQ(cli.exitCode, 2);

  std::unique_ptr<MainWindow> window(createMainWindow());
  window->show();
  window->openPaths({broken});
  ASSERT_TRUE(waitUntil([&] { return !window->task().isRunning(); }));
  QMessageBox* box = findErrorDialog();
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->text().contains("broken_export.txt, line 30, column")) << box->text().toStdString();
  EXPECT_TRUE(box->informativeText().contains(broken)) << box->informativeText().toStdString();
  // The CLI names the same place.
  EXPECT_NE(cli.err.find("broken_export.txt:30:"), std::string::npos) << cli.err;
  saveScreenshot(*window, "shear_error_window");
  saveScreenshot(*box, "shear_error_dialog");
  box->close();
  EXPECT_TRUE(qobject_cast<ShearView*>(window->view("shear"))->openFilesList().isEmpty());
}

}  // namespace
}  // namespace powdertwin::gui

namespace powdertwin::gui {
namespace {

TEST(ShearView, ShowsDecimalCommasWhereTheLocaleUsesThem) {
  app();
  const QLocale saved;
  QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
  {
    std::unique_ptr<MainWindow> window(createMainWindow());
    window->show();
    window->openPaths({sourcePath("data/shear/nmc622-old_05kPa_r1.txt")});
    ASSERT_TRUE(waitUntil([&] { return !window->task().isRunning(); }));
    auto* table = window->view("shear")->findChild<QTableWidget*>("shearResults");
    ASSERT_EQ(table->rowCount(), 1);
    const QString sigma1 = table->item(0, column(*table, "σ1"))->text();
    EXPECT_TRUE(sigma1.contains(',') && !sigma1.contains('.')) << sigma1.toStdString();
    EXPECT_TRUE(sigma1.endsWith("kPa"));
    EXPECT_TRUE(table->item(0, column(*table, "φe"))->text().contains(','));
    // The CSV uses ';' between fields and keeps the decimal comma.
    const QString csv = tableToCsv(*table->model());
    EXPECT_TRUE(csv.section('\n', 0, 0).contains("σ1 [kPa]"));
    EXPECT_TRUE(csv.section('\n', 1, 1).contains(';'));
    saveScreenshot(*window, "shear_view_german_locale");
  }
  QLocale::setDefault(saved);
}

}  // namespace
}  // namespace powdertwin::gui
