/* A plug-in built for a future ABI: `demkit verify plugin` must refuse it (exit 2, one line
 * naming the version), never call into it. tests/verify_cli.cmake. */
#include <stddef.h>

#include "demkit/contact_plugin.h"

static const demkit_contact_plugin table = {DEMKIT_PLUGIN_ABI_VERSION + 998,
                                            sizeof(demkit_contact_plugin),
                                            "abi-mismatch",
                                            NULL,
                                            NULL,
                                            NULL,
                                            NULL};

DEMKIT_PLUGIN_EXPORT const demkit_contact_plugin* demkit_contact_plugin_entry(void) {
  return &table;
}
