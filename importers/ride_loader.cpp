#include "importers/ride_loader.h"
