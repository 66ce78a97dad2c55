# redocly lint configuration for openapi.yaml (run by
# scripts/check-openapi.sh). Starts from the recommended rules with every
# warning made an error, then turns off the few that do not fit this API;
# each with its reason.
extends:
  - recommended-strict
# Sends nothing about our runs to Redocly.
telemetry: 'off'
rules:
  # The info object names no licence: the project has not chosen one, and
  # the description should not invent it.
  info-license: 'off'
  # Several operations have no client error to report: the probes
  # (/livez, /readyz), the static documents (/v1/presets, /openapi.yaml,
  # /metrics) and every OPTIONS preflight. The routing errors (404 for an
  # unknown path, 405 for another method) apply to every path and are
  # documented once, in x-unrouted-responses.
  operation-4xx-response: 'off'
  # The rule wants every name in `required` to be declared in the same
  # schema object. Our mutually exclusive forms (AirfoilInput, JobRequest,
  # the LE-only members of Step, the numbers of a ResultRow) declare the
  # properties once on the enclosing schema and list them in `required`
  # inside oneOf/not/if/then branches, which the rule does not look
  # through.
  no-required-schema-properties-undefined: 'off'
