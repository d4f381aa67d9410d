// View is an interface; this file gives its signals a home for moc.
#include "gui/app/View.h"
