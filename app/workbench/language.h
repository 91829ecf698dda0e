#pragma once

#include <QString>
#include <QStringList>

#include "settings/preference.h"

namespace airmotor {

/// The interface language chosen in Tools > Settings: "" follows the system's locale, else one of
/// the codes of availableLanguages() ("en", "de", "zh_CN"). Read once, at start.
inline const Preference<QString> kLanguagePreference{QStringLiteral("Interface/language")};

/// The languages the workbench ships, as codes ("en" is the source language, no translation).
QStringList availableLanguages();

/// A language's name in that language ("Deutsch", "简体中文"); the code itself when unknown.
QString nativeLanguageName(const QString& code);

/// Installs the translators for `code` ("" = the system's locale) on the application, before any
/// window is created: the workbench's own (":/i18n/airmotor_<code>.qm") and Qt's standard
/// dialogs' (qtbase_<code>.qm from QLibraryInfo::TranslationsPath, when Debian's
/// qt6-translations-l10n is installed). The translators are children of the application. Returns
/// the code of the workbench translation installed, or an empty string when none applies
/// (English, or a language without a translation): the interface then stays English.
QString installTranslators(const QString& code);

}  // namespace airmotor
