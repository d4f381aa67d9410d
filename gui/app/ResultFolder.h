// SPDX-License-Identifier: Apache-2.0
#pragma once
// The folder a command-line job writes its result into (`calibrate --out DIR`, `diagnose --out
// DIR`), as the views that show such results open and start them.
#include <QPair>
#include <QString>

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <utility>

class QWidget;

namespace powdertwin::gui {

// What a result must hold: a key and the kind of its value.
struct ResultKey {
  const char* name;
  nlohmann::json::value_t kind;  // object, array, string or number_float (any number)
};

// The number at `key` of a result's object; NaN when it is missing or not a number.
double numberAt(const nlohmann::json& j, const char* key);

// The result file `name` ("calibration.json") given it or the folder holding it; read as JSON
// (InputError at its line and column) and checked for `keys` (InputError naming the first key
// missing or of the wrong kind, and the command that writes such a file).
nlohmann::json readResultFile(QString& path, const QString& name, const char* command, std::initializer_list<ResultKey> keys);

// Asks for a config, then for the folder its result goes to (beside the config to start with);
// both empty when either is cancelled.
QPair<QString, QString> askConfigAndFolder(QWidget* parent, const QString& title, const QString& filter);

}  // namespace powdertwin::gui
