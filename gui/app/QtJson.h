// SPDX-License-Identifier: Apache-2.0
#pragma once
// The library's JSON (nlohmann) and Qt's, for views that keep library results in the project file.
#include <QByteArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <nlohmann/json.hpp>

namespace powdertwin::gui {

inline QJsonObject toQJson(const nlohmann::json& j) {
  return QJsonDocument::fromJson(QByteArray::fromStdString(j.dump())).object();
}

inline nlohmann::json fromQJson(const QJsonObject& o) {
  return nlohmann::json::parse(QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString());
}

}  // namespace powdertwin::gui
