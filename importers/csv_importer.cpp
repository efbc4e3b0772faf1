#include "importers/csv_importer.h"
