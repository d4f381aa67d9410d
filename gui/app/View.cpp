// SPDX-License-Identifier: Apache-2.0
// View is an interface; this file gives its signals a home for moc.
#include "gui/app/View.h"
