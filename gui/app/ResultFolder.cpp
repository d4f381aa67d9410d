// SPDX-License-Identifier: Apache-2.0
#include "gui/app/ResultFolder.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QObject>

#include <cmath>

#include "libanalysis/common/InputError.h"
#include "libanalysis/common/JsonFields.h"
#include "libanalysis/common/TextFile.h"

namespace powdertwin::gui {
namespace {

bool ofKind(const nlohmann::json& v, nlohmann::json::value_t kind) {
  using K = nlohmann::json::value_t;
  return kind == K::number_float ? v.is_number() : v.type() == kind;
}

const char* kindName(nlohmann::json::value_t kind) {
  using K = nlohmann::json::value_t;
  switch (kind) {
    case K::object: return "an object";
    case K::array: return "an array";
    case K::string: return "text";
    default: return "a number";
  }
}

}  // namespace

double numberAt(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : std::nan("");
}

nlohmann::json readResultFile(QString& path, const QString& name, const char* command, std::initializer_list<ResultKey> keys) {
  if (QFileInfo(path).isDir()) path = QDir(path).filePath(name);
  const std::string file = path.toStdString();
  nlohmann::json j = parseJsonText(text::readFileBytes(file), file);
  const std::string expected = "expected the " + name.toStdString() + " that powdertwin " + command + " --out DIR writes";
  for (const ResultKey& key : keys) {
    if (!j.is_object() || !j.contains(key.name))
      throw InputError(file, std::string("not a ") + command + " result: the key \"" + key.name + "\" is missing (" +
                                 expected + ")");
    if (!ofKind(j[key.name], key.kind))
      throw InputError(file, std::string("not a ") + command + " result: the key \"" + key.name + "\" must be " +
                                 kindName(key.kind) + " (" + expected + ")");
  }
  return j;
}

QPair<QString, QString> askConfigAndFolder(QWidget* parent, const QString& title, const QString& filter) {
  const QString config = QFileDialog::getOpenFileName(parent, title, QString(), filter);
  if (config.isEmpty()) return {};
  const QString out = QFileDialog::getExistingDirectory(
      parent, QObject::tr("Folder for the result (a run stopped there continues)"), QFileInfo(config).absolutePath());
  if (out.isEmpty()) return {};
  return {config, out};
}

}  // namespace powdertwin::gui
