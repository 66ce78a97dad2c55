# cfacs API description (OpenAPI 3.1, JSON Schema 2020-12).
#
# The machine-readable form of docs/http-api.md, the contract of the daemon
# build/cfacsd: every route and method under `paths`, with its parameters,
# request body, and every status it answers (the error ones as RFC 9457
# problem documents), their headers and bodies. components/schemas holds
# the JSON documents of the api/ layer, each field taken from that code:
# the airfoil input (api/airfoil_json.c), the smoothing recipe
# (api/recipe.c), the result document (api/document.c), the comparison
# document (api/compare_doc.c), and the daemon's own documents
# (requests, jobs, result tables, problems).
#
# Checked by: tests/api/test_openapi.c (the result and comparison
# schemas list exactly the members `cfacs smooth` and `cfacs compare`
# write); scripts/check-openapi.sh DIR
# (`redocly lint`, configured in redocly.yaml, then
# tests/openapi/validate.mjs, which validates responses recorded by the
# integration tests against this file).
#
# Each normative behaviour carries `x-req: R-<AREA>-<NNN>` (one id, or a
# list when one object states several), unique in this file, so that the
# tests can cite it in a comment (style.md rule 15). Ids are never reused.
#
# Responses no path lists: a request to a path not listed here is answered
# as components/responses/NotFound, one to a listed path with a method it
# does not list as components/responses/MethodNotAllowed (see
# `x-unrouted-responses`; validate.mjs reads it).
#
# Layout rule kept for the test's line reader: schema names at indent 4,
# their keywords at 6, property names at 8; nested objects of the result
# document are separate schemas reached through $ref.
openapi: 3.1.0
jsonSchemaDialect: https://json-schema.org/draft/2020-12/schema
info:
  title: cfacs
  version: 0.1.0
  description: >-
    Curvature-based smoothing of airfoil coordinates (CFACS). An airfoil is
    read from JSON or a coordinate file, smoothed step by step with a
    recipe, and reported as one result document: the smoothed geometry,
    the diagnostics of every step, curvature before and after, and a
    geometry summary. The daemon `cfacsd` serves the same documents over
    HTTP, synchronously (`/v1/smooth`, `/v1/curvature`, and `/v1/compare`,
    which runs one step with CFACS and the baseline methods side by side)
    or as durable jobs of many variants (`/v1/jobs`).


    All bodies are UTF-8 JSON unless said otherwise. Times are RFC 3339 UTC
    strings with milliseconds (`2026-12-13T15:20:31.042Z`). Every response
    carries `X-Request-Id` and `Cache-Control: no-store`, except the
    dashboard's files (`/` and `/assets/{name}`), which carry
    `Cache-Control: no-cache` and an `ETag`. CORS: the
    daemon's `--cors-origins a,b` (default none; `*` allows any origin)
    lists the allowed origins; a request whose `Origin` is in the list
    gets `Access-Control-Allow-Origin: <origin>` and `Vary: Origin` on its
    response, whatever the route.


    Access control: started with `--tokens FILE`, the daemon asks every
    operation that lists `security` for an `Authorization: Bearer` token
    holding the scopes named there (401 unauthorized without a valid
    token, 403 forbidden without the scope), and jobs belong to the
    principal that submitted them (another principal's job is 404).
    Without `--tokens`, allowed on a loopback listen only, no token is
    asked for. Every request's `Host` must name the daemon (421
    misdirected-request otherwise). With `--tls-cert`, TLS 1.2 and 1.3
    only, and `Strict-Transport-Security` on every answer.
# Access control (docs/http-api.md, "Access control"): with --tokens, every
# operation that lists `security` needs an `Authorization: Bearer` token
# whose principal holds the scopes named there (an empty list: any valid
# token; `admin` holds every scope). The others (health probes, CORS
# preflights) are open, hence no default here. Without --tokens (allowed
# on a loopback listen only) no token is asked for at all.
security: []
servers:
  - url: /
    description: The daemon's own address (`cfacsd --listen`).
tags:
  - name: smoothing
    description: Synchronous runs.
  - name: jobs
    description: Durable jobs of one or many variants.
  - name: service
    description: Presets, this description, health and metrics.
  - name: dashboard
    description: >-
      The single-page dashboard (web/README.md) and its files, built into
      the daemon; the page uses only the operations above.
x-unrouted-responses:
  description: >-
    The answers to requests that no operation below matches, by case, as a
    map from status to the reference of a response under
    components/responses. unknown-path: a path not listed under `paths`
    (any method); other-method: a listed path with a method it does not
    list, whose Allow header names exactly the methods listed for it.
  unknown-path:
    '404': '#/components/responses/NotFound'
    '421': '#/components/responses/Misdirected'
  other-method:
    '405': '#/components/responses/MethodNotAllowed'
    '421': '#/components/responses/Misdirected'
paths:
  /v1/smooth:
    parameters:
      - $ref: '#/components/parameters/RequestId'
    post:
      operationId: smooth
      tags: [smoothing]
      summary: Smooth an airfoil
      description: >-
        Runs the recipe on the airfoil and answers with the result document
        (exactly what `cfacs smooth` writes), or with the smoothed airfoil
        as a Selig file when the request's `Accept` prefers `text/plain`.
        A step that does not reach its epsilon is an outcome reported in
        the document (status 200), not an error.
      x-req: R-SMOOTH-001
      requestBody:
        $ref: '#/components/requestBodies/Smooth'
      security:
        - bearerAuth: [smooth]
      responses:
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '421':
          $ref: '#/components/responses/Misdirected'
        '200':
          description: The run succeeded.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control'
          content:
            application/json:
              x-req: R-SMOOTH-002
              schema:
                description: A result document with "steps".
                allOf:
                  - $ref: '#/components/schemas/ResultDocument'
                  - required: [steps]
            text/plain:
              x-req: R-SMOOTH-003
              schema:
                $ref: '#/components/schemas/SeligText'
        '400':
          $ref: '#/components/responses/BadBody'
        '406':
          description: >-
            The request's `Accept` allows neither `application/json` nor
            `text/plain` (nor `*/*`).
          x-req: R-SMOOTH-004
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control'
          content:
            application/problem+json:
              schema:
                allOf:
                  - $ref: '#/components/schemas/HttpProblem'
                  - properties:
                      type:
                        const: urn:cfacs:problem:not-acceptable
                      status:
                        const: 406
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/RunUnprocessable'
        '500':
          $ref: '#/components/responses/Internal'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
    options:
      operationId: preflightSmooth
      tags: [smoothing]
      summary: CORS preflight
      responses:
        '421':
          $ref: '#/components/responses/Misdirected'
        '204':
          $ref: '#/components/responses/Preflight'

  /v1/curvature:
    parameters:
      - $ref: '#/components/parameters/RequestId'
    post:
      operationId: curvature
      tags: [smoothing]
      summary: Analyse an airfoil
      description: >-
        Analyses the airfoil without smoothing it and answers with the
        analysis document (what `cfacs curvature` writes): a result
        document without "steps", whose "after" values equal the "before"
        ones.
      x-req: R-CURV-001
      requestBody:
        $ref: '#/components/requestBodies/Curvature'
      security:
        - bearerAuth: [smooth]
      responses:
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '421':
          $ref: '#/components/responses/Misdirected'
        '200':
          description: The analysis document.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control'
          content:
            application/json:
              schema:
                description: A result document without "steps".
                allOf:
                  - $ref: '#/components/schemas/ResultDocument'
                  - not:
                      required: [steps]
        '400':
          $ref: '#/components/responses/BadBody'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/RunUnprocessable'
        '500':
          $ref: '#/components/responses/Internal'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
    options:
      operationId: preflightCurvature
      tags: [smoothing]
      summary: CORS preflight
      responses:
        '421':
          $ref: '#/components/responses/Misdirected'
        '204':
          $ref: '#/components/responses/Preflight'

  /v1/compare:
    parameters:
      - $ref: '#/components/parameters/RequestId'
    post:
      operationId: compare
      tags: [smoothing]
      summary: Compare smoothing methods
      description: >-
        Runs one step description on the airfoil with every listed method
        (CFACS, the smoothing spline, CDISC; default all three) at the same
        epsilon, each as a one-step recipe, and answers with the comparison
        document (exactly what `cfacs compare` writes). A method that does
        not reach epsilon is an outcome in its step (status 200), not an
        error.
      x-req: R-CMP-001
      requestBody:
        $ref: '#/components/requestBodies/Compare'
      security:
        - bearerAuth: [smooth]
      responses:
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '421':
          $ref: '#/components/responses/Misdirected'
        '200':
          description: The comparison document.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/CompareDocument'
        '400':
          $ref: '#/components/responses/BadBody'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/RunUnprocessable'
        '500':
          $ref: '#/components/responses/Internal'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
    options:
      operationId: preflightCompare
      tags: [smoothing]
      summary: CORS preflight
      responses:
        '421':
          $ref: '#/components/responses/Misdirected'
        '204':
          $ref: '#/components/responses/Preflight'

  /v1/jobs:
    parameters:
      - $ref: '#/components/parameters/RequestId'
    post:
      operationId: createJob
      tags: [jobs]
      summary: Submit a job
      description: >-
        Stores the job and its variants durably and answers at once; the
        variants run on the worker pool. Poll the `Location`, no sooner
        than `Retry-After` seconds. Checks of the geometry and the
        numerical run happen per variant: a variant that fails is reported
        in the result table, not here.
      x-req: R-JOB-001
      parameters:
        - $ref: '#/components/parameters/IdempotencyKey'
      requestBody:
        $ref: '#/components/requestBodies/Job'
      security:
        - bearerAuth: [jobs:submit]
      responses:
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '421':
          $ref: '#/components/responses/Misdirected'
        '202':
          description: >-
            The job was accepted (or, for a replayed `Idempotency-Key`, the
            job the first request created, with `Idempotent-Replayed`).
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control'
            Location:
              $ref: '#/components/headers/Location'
            Retry-After:
              $ref: '#/components/headers/Retry-After-Poll'
            Idempotent-Replayed:
              $ref: '#/components/headers/Idempotent-Replayed'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Job'
        '400':
          description: >-
            The body is not one JSON value, nests deeper than 32, or the
            `Idempotency-Key` is not 1 to 128 printable ASCII characters.
          x-req: R-JOB-005
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control'
          content:
            application/problem+json:
              schema:
                allOf:
                  - $ref: '#/components/schemas/HttpProblem'
                  - properties:
                      type:
                        enum:
                          - urn:cfacs:problem:invalid-json
                          - urn:cfacs:problem:too-deep
                          - urn:cfacs:problem:invalid-parameter
                      status:
                        const: 400
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          description: >-
            Field errors (`invalid-field`, with `errors`), or an
            `Idempotency-Key` already used with another body
            (`idempotency-key-reuse`).
          x-req: R-JOB-006
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control'
          content:
            application/problem+json:
              schema:
                allOf:
                  - $ref: '#/components/schemas/HttpProblem'
                  - properties:
                      type:
                        enum:
                          - urn:cfacs:problem:invalid-field
                          - urn:cfacs:problem:idempotency-key-reuse
                      status:
                        const: 422
        '500':
          $ref: '#/components/responses/Internal'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
    get:
      operationId: listJobs
      tags: [jobs]
      summary: List jobs
      description: >-
        The jobs, newest first, one page at a time: follow `next_cursor`
        (passed back as `cursor`) until it is null.
      x-req: R-LIST-001
      parameters:
        - $ref: '#/components/parameters/Limit'
        - $ref: '#/components/parameters/Cursor'
        - $ref: '#/components/parameters/StateFilter'
      security:
        - bearerAuth: [jobs:read]
      responses:
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '421':
          $ref: '#/components/responses/Misdirected'
        '200':
          description: One page of jobs.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/JobList'
        '400':
          $ref: '#/components/responses/BadParameter'
        '500':
          $ref: '#/components/responses/Internal'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
    options:
      operationId: preflightJobs
      tags: [jobs]
      summary: CORS preflight
      responses:
        '421':
          $ref: '#/components/responses/Misdirected'
        '204':
          $ref: '#/components/responses/Preflight'

  /v1/jobs/{id}:
    parameters:
      - $ref: '#/components/parameters/RequestId'
      - $ref: '#/components/parameters/JobId'
    get:
      operationId: getJob
      tags: [jobs]
      summary: Get a job
      x-req: R-JOB-010
      security:
        - bearerAuth: [jobs:read]
      responses:
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '421':
          $ref: '#/components/responses/Misdirected'
        '200':
          description: The job.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Job'
        '404':
          $ref: '#/components/responses/NotFound'
        '500':
          $ref: '#/components/responses/Internal'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
    delete:
      operationId: cancelJob
      tags: [jobs]
      summary: Cancel a job
      description: >-
        Cancels a job that has not finished: variants not yet finished
        become `cancelled` and are not run; finished variants keep their
        results.
      x-req: R-CANCEL-001
      security:
        - bearerAuth: [jobs:submit]
      responses:
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '421':
          $ref: '#/components/responses/Misdirected'
        '200':
          description: The job, now `cancelled`.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control'
          content:
            application/json:
              schema:
                allOf:
                  - $ref: '#/components/schemas/Job'
                  - properties:
                      state:
                        const: cancelled
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          description: >-
            The job had already finished (`succeeded`, `failed` or
            `cancelled`); it is left unchanged.
          x-req: R-CANCEL-002
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control'
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/ConflictProblem'
        '500':
          $ref: '#/components/responses/Internal'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
    options:
      operationId: preflightJob
      tags: [jobs]
      summary: CORS preflight
      responses:
        '421':
          $ref: '#/components/responses/Misdirected'
        '204':
          $ref: '#/components/responses/Preflight'

  /v1/jobs/{id}/result:
    parameters:
      - $ref: '#/components/parameters/RequestId'
      - $ref: '#/components/parameters/JobId'
    get:
      operationId: getJobResult
      tags: [jobs]
      summary: Get a job's result table
      description: >-
        One row per variant, in variant order, available at any time: rows
        of succeeded variants carry their numbers, the others show their
        state (and, for a failed variant, its error).
      x-req: R-RESULT-001
      security:
        - bearerAuth: [jobs:read]
      responses:
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '421':
          $ref: '#/components/responses/Misdirected'
        '200':
          description: The result table.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ResultTable'
        '404':
          $ref: '#/components/responses/NotFound'
        '500':
          $ref: '#/components/responses/Internal'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
    options:
      operationId: preflightJobResult
      tags: [jobs]
      summary: CORS preflight
      responses:
        '421':
          $ref: '#/components/responses/Misdirected'
        '204':
          $ref: '#/components/responses/Preflight'

  /v1/jobs/{id}/variants/{k}:
    parameters:
      - $ref: '#/components/parameters/RequestId'
      - $ref: '#/components/parameters/JobId'
      - $ref: '#/components/parameters/VariantIndex'
    get:
      operationId: getVariantDocument
      tags: [jobs]
      summary: Get a variant's result document
      x-req: R-VARIANT-001
      security:
        - bearerAuth: [jobs:read]
      responses:
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '421':
          $ref: '#/components/responses/Misdirected'
        '200':
          description: >-
            The variant's result document, as POST /v1/smooth would have
            answered for its recipe.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control'
          content:
            application/json:
              schema:
                description: A result document with "steps".
                allOf:
                  - $ref: '#/components/schemas/ResultDocument'
                  - required: [steps]
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          description: >-
            The variant has not succeeded (it is queued, running, failed or
            cancelled), so it has no document; its row in the result table
            says why.
          x-req: R-VARIANT-002
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control'
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/ConflictProblem'
        '500':
          $ref: '#/components/responses/Internal'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
    options:
      operationId: preflightVariant
      tags: [jobs]
      summary: CORS preflight
      responses:
        '421':
          $ref: '#/components/responses/Misdirected'
        '204':
          $ref: '#/components/responses/Preflight'

  /v1/presets:
    parameters:
      - $ref: '#/components/parameters/RequestId'
    get:
      operationId: listPresets
      tags: [service]
      summary: List the recipe presets
      description: >-
        Every name a recipe's "preset" accepts, with the steps it stands
        for, each step written in full (defaults included).
      x-req: R-PRESET-001
      security:
        - bearerAuth: []
      responses:
        '401':
          $ref: '#/components/responses/Unauthorized'
        '421':
          $ref: '#/components/responses/Misdirected'
        '200':
          description: The presets.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Presets'
        '500':
          $ref: '#/components/responses/Internal'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
    options:
      operationId: preflightPresets
      tags: [service]
      summary: CORS preflight
      responses:
        '421':
          $ref: '#/components/responses/Misdirected'
        '204':
          $ref: '#/components/responses/Preflight'

  /openapi.yaml:
    parameters:
      - $ref: '#/components/parameters/RequestId'
    get:
      operationId: getOpenapi
      tags: [service]
      summary: This interface description
      description: This file, as shipped with the daemon.
      x-req: R-SPEC-001
      security:
        - bearerAuth: []
      responses:
        '401':
          $ref: '#/components/responses/Unauthorized'
        '421':
          $ref: '#/components/responses/Misdirected'
        '200':
          description: The OpenAPI description.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control'
          content:
            application/yaml:
              schema:
                type: string
                minLength: 1
        '500':
          $ref: '#/components/responses/Internal'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
    options:
      operationId: preflightOpenapi
      tags: [service]
      summary: CORS preflight
      responses:
        '421':
          $ref: '#/components/responses/Misdirected'
        '204':
          $ref: '#/components/responses/Preflight'

  /livez:
    parameters:
      - $ref: '#/components/parameters/RequestId'
    get:
      operationId: livez
      tags: [service]
      summary: Liveness
      description: Answers 200 for as long as the process serves, draining or not.
      x-req: R-HEALTH-001
      responses:
        '421':
          $ref: '#/components/responses/Misdirected'
        '200':
          description: The process serves.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control'
            Strict-Transport-Security:
              $ref: '#/components/headers/Strict-Transport-Security'
          content:
            application/json:
              schema:
                allOf:
                  - $ref: '#/components/schemas/Health'
                  - properties:
                      status:
                        const: ok
    options:
      operationId: preflightLivez
      tags: [service]
      summary: CORS preflight
      responses:
        '421':
          $ref: '#/components/responses/Misdirected'
        '204':
          $ref: '#/components/responses/Preflight'

  /readyz:
    parameters:
      - $ref: '#/components/parameters/RequestId'
    get:
      operationId: readyz
      tags: [service]
      summary: Readiness
      description: Whether the daemon takes new work.
      responses:
        '421':
          $ref: '#/components/responses/Misdirected'
        '200':
          description: Ready.
          x-req: R-HEALTH-002
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control'
          content:
            application/json:
              schema:
                allOf:
                  - $ref: '#/components/schemas/Health'
                  - properties:
                      status:
                        const: ready
        '503':
          description: >-
            Not ready: `draining` from SIGTERM on, `store_unavailable` while
            the job store fails. A Health document, not a problem.
          x-req: R-HEALTH-003
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control'
          content:
            application/json:
              schema:
                allOf:
                  - $ref: '#/components/schemas/Health'
                  - properties:
                      status:
                        enum: [draining, store_unavailable]
    options:
      operationId: preflightReadyz
      tags: [service]
      summary: CORS preflight
      responses:
        '421':
          $ref: '#/components/responses/Misdirected'
        '204':
          $ref: '#/components/responses/Preflight'

  /metrics:
    parameters:
      - $ref: '#/components/parameters/RequestId'
    get:
      operationId: metrics
      tags: [service]
      summary: Prometheus metrics
      description: >-
        Prometheus text exposition format 0.0.4 (`text/plain;
        version=0.0.4`). Families: `cfacs_http_requests_total{route,method,status}`
        (counter), `cfacs_http_request_duration_seconds` (histogram by
        route; buckets 0.5 ms to 10 s), `cfacs_queue_depth` (sync tasks
        waiting), `cfacs_queue_capacity`, `cfacs_jobs{state}` and
        `cfacs_variants{state}` (from the store), `cfacs_workers`,
        `cfacs_workers_busy`, `cfacs_rejected_total{reason}`,
        `cfacs_variant_attempts_total`.
      x-req: R-METRICS-001
      security:
        - bearerAuth: [metrics]
      responses:
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '421':
          $ref: '#/components/responses/Misdirected'
        '200':
          description: The metrics.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control'
          content:
            text/plain:
              schema:
                type: string
        '500':
          $ref: '#/components/responses/Internal'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
    options:
      operationId: preflightMetrics
      tags: [service]
      summary: CORS preflight
      responses:
        '421':
          $ref: '#/components/responses/Misdirected'
        '204':
          $ref: '#/components/responses/Preflight'

  /:
    parameters:
      - $ref: '#/components/parameters/RequestId'
    get:
      operationId: getDashboard
      tags: [dashboard]
      summary: The dashboard page
      description: >-
        The dashboard's HTML page (web/dist/index.html, embedded in the
        daemon at build time). It loads its script and style from
        /assets/ and nothing from other hosts.
      x-req: R-WEB-001
      parameters:
        - $ref: '#/components/parameters/IfNoneMatch'
      responses:
        '200':
          description: The page.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control-Static'
            ETag:
              $ref: '#/components/headers/ETag'
          content:
            text/html:
              schema:
                type: string
                minLength: 1
        '304':
          $ref: '#/components/responses/NotModified'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
    options:
      operationId: preflightDashboard
      tags: [dashboard]
      summary: CORS preflight
      responses:
        '204':
          $ref: '#/components/responses/Preflight'

  /assets/{name}:
    parameters:
      - $ref: '#/components/parameters/RequestId'
      - name: name
        in: path
        required: true
        description: >-
          A file name of the dashboard's build (app.js, app.css, ...).
          Names are looked up in the daemon's embedded table only; any
          other name, including one with "/" or "..", is 404.
        schema:
          type: string
          pattern: '^[A-Za-z0-9._-]{1,64}$'
    get:
      operationId: getDashboardAsset
      tags: [dashboard]
      summary: A file of the dashboard
      description: >-
        One of the dashboard's files, with the Content-Type of its
        extension (text/javascript, text/css, text/html; charset utf-8);
        /assets/index.html is the page of GET /.
      x-req: R-WEB-002
      parameters:
        - $ref: '#/components/parameters/IfNoneMatch'
      responses:
        '200':
          description: The file.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control-Static'
            ETag:
              $ref: '#/components/headers/ETag'
          content:
            text/javascript:
              schema:
                type: string
                minLength: 1
            text/css:
              schema:
                type: string
                minLength: 1
            text/html:
              schema:
                type: string
                minLength: 1
        '304':
          $ref: '#/components/responses/NotModified'
        '404':
          $ref: '#/components/responses/NotFound'
        '503':
          $ref: '#/components/responses/ServiceUnavailable'
    options:
      operationId: preflightDashboardAsset
      tags: [dashboard]
      summary: CORS preflight
      responses:
        '204':
          $ref: '#/components/responses/Preflight'

components:
  schemas:
    Point:
      description: One point [x, y]; both finite numbers.
      type: array
      prefixItems:
        - type: number
        - type: number
      minItems: 2
      maxItems: 2

    AirfoilInput:
      description: >-
        An airfoil, in exactly one of three forms: "coordinates" (one Selig
        contour, TE -> upper -> LE -> lower -> TE), "upper" with "lower"
        (each surface LE -> TE), or "text" (the contents of a coordinate
        file, with an optional "format"). The "coordinates" contour is
        split at the point of smallest x (ties go to the point farthest
        from the midpoint of the first and last points); both surfaces
        share that LE point and each needs at least 5 points; the two
        surfaces together (the LE point counted on each) hold at most
        100000, the solver's workspace (413 limit-exceeded past it). Unknown
        fields are rejected, and so are repeated ones. Geometry checks
        (monotonic x, LE at the origin when "normalize" is false) are made
        by the normalization step, not by this schema.
      type: object
      properties:
        coordinates:
          description: >-
            One Selig contour. At least 9 points (5 per surface, sharing
            the LE) and at most 99999 (two surfaces of 100000 points
            together, sharing the LE).
          type: array
          minItems: 9
          maxItems: 99999
          items:
            $ref: '#/components/schemas/Point'
        upper:
          description: The upper surface, LE -> TE; requires "lower".
          type: array
          minItems: 5
          maxItems: 100000
          items:
            $ref: '#/components/schemas/Point'
        lower:
          description: The lower surface, LE -> TE; requires "upper".
          type: array
          minItems: 5
          maxItems: 100000
          items:
            $ref: '#/components/schemas/Point'
        text:
          description: >-
            A coordinate file (at most 16 MiB), read as by the file reader
            (airfoil_io_parse) in the layout given by "format". Its title
            line names the airfoil when "name" is absent.
          type: string
        format:
          description: The layout of "text"; allowed only with "text".
          type: string
          enum: [auto, selig, lednicer, two_surfaces]
          default: auto
        name:
          description: The airfoil's name; at most 200 bytes of UTF-8.
          type: string
          maxLength: 200
        normalize:
          description: >-
            Whether to normalize the section (LE at the origin, chord 1)
            before smoothing.
          type: boolean
          default: true
      additionalProperties: false
      oneOf:
        - title: coordinates
          required: [coordinates]
          not:
            anyOf:
              - required: [upper]
              - required: [lower]
              - required: [text]
              - required: [format]
        - title: upper and lower
          required: [upper, lower]
          not:
            anyOf:
              - required: [coordinates]
              - required: [text]
              - required: [format]
        - title: text
          required: [text]
          not:
            anyOf:
              - required: [coordinates]
              - required: [upper]
              - required: [lower]

    Recipe:
      description: >-
        A smoothing recipe: either a list of steps, run in order, or a
        named preset. The preset "cleanup" is the paper's final clean-up:
        an upper full-chord step with epsilon at most 0.001, a lower
        full-chord step with at most 0.01 and an LE section step with at
        most 0.001 (upper limits: a step the jump bounds stop short of its
        epsilon did all it may), all else default. The preset "auto" is
        the paper's Step 3 automated: on each surface (full chord) the
        smallest epsilon in [0.001, 0.25] whose result has at most 6
        curvature extrema (upper) or 8 (lower), then an LE section step
        with epsilon at most 0.001. GET /v1/presets lists their steps.
        Unknown and repeated fields are rejected.
      type: object
      properties:
        steps:
          type: array
          minItems: 1
          maxItems: 64
          items:
            $ref: '#/components/schemas/RecipeStep'
        preset:
          type: string
          enum: [cleanup, auto]
      additionalProperties: false
      oneOf:
        - required: [steps]
        - required: [preset]

    RecipeStep:
      description: >-
        One smoothing step: an upper or lower surface step (method.md 2,
        or a baseline of method.md 6 chosen by "method") or an LE section
        step (method.md 3, CFACS only). Fields by kind: every upper/lower
        step takes "segment", "thickness" and "alpha_bar"; CFACS steps
        also "knot_reduction", "tau0" and "tau" (and thickness "mode");
        smoothing-spline steps thickness "hold"; CDISC steps "lambda",
        "sweeps", "param" and "rescale_thickness". "le" steps take only
        "beta", "delta" and "fix_le_point". A field that does not apply to
        the step's kind is a field error, as are unknown and repeated
        fields. "epsilon" is required except for CDISC, where it is the
        optional early-stop target, and for a CFACS upper/lower step with
        a "target", which searches it.
      x-req: R-RECIPE-001
      type: object
      required: [surface]
      properties:
        surface:
          description: What the step treats.
          type: string
          enum: [upper, lower, le]
        epsilon:
          description: >-
            The target change E, in percent of chord. A number is exact:
            CFACS and the smoothing spline search their parameter so that
            E equals it, and a step that does not reach it is not met
            (CLI exit 1); CDISC stops at the first sweep whose E reaches
            it (without it, CDISC runs all its sweeps). {"max": x} is an
            upper limit: the same step, but a result the jump bounds stop
            short of x (epsilon_too_large) or a segment with nothing to
            move (no_free_point) is met. With a "target", {"min": a,
            "max": b} is the search range (defaults 0.0005 and 0.5; a <
            b; a number is then an error).
          x-req: R-RECIPE-010
          type: [number, object]
          oneOf:
            - type: number
              exclusiveMinimum: 0
              maximum: 100
            -
              $ref: '#/components/schemas/EpsilonRange'
        target:
          $ref: '#/components/schemas/RecipeTarget'
        method:
          description: >-
            The smoothing method: "cfacs" (method.md 2), or a baseline of
            method.md 6 for trade studies: "smoothing_spline" (the
            classical cubic smoothing spline on the same knots t =
            x^abar, endpoints exact, the same epsilon search) or "cdisc"
            (Campbell's local smoothing with Akima interpolation in Jacobi
            sweeps). LE steps take "cfacs" only.
          x-req: R-RECIPE-002
          type: string
          enum: [cfacs, smoothing_spline, cdisc]
          default: cfacs
        segment:
          description: >-
            The chord segment [x_start, x_end] to smooth, each in [0, 1],
            x_start < x_end; points outside stay fixed (CDISC's
            "rescale_thickness" excepted). Upper/lower only.
          type: array
          prefixItems:
            - type: number
              minimum: 0
              maximum: 1
            - type: number
              minimum: 0
              maximum: 1
          minItems: 2
          maxItems: 2
          default: [0, 1]
        thickness:
          $ref: '#/components/schemas/RecipeThickness'
        knot_reduction:
          description: >-
            "auto" (the smallest n0 meeting 0.05 epsilon), "off", or a fixed
            n0, the 1-based first reduced row (at most 99996 here; the real
            bound, n - 4, is checked against the data). CFACS upper/lower
            only.
          oneOf:
            - type: string
              enum: [auto, 'off']
            - type: integer
              minimum: 1
              maximum: 99996
          default: auto
        tau0:
          description: Scaling of the paper's tau weights. CFACS upper/lower only.
          type: number
          exclusiveMinimum: 0
          default: 1.0e-6
        tau:
          description: >-
            The weights: "paper" (Eq. 15) or "uniform" (all 1). CFACS
            upper/lower only.
          type: string
          enum: [paper, uniform]
          default: paper
        alpha_bar:
          description: >-
            Overrides the parameterization exponent, which is otherwise
            derived from the data. Upper/lower only (for CDISC, the
            exponent of t with "param": "t" and of the diagnostics).
          type: number
          exclusiveMinimum: 0
        lambda:
          description: >-
            CDISC: the weight of the old value in y <- lambda y + (1 -
            lambda) y*, in (0, 1]; 1 changes nothing.
          type: number
          exclusiveMinimum: 0
          maximum: 1
          default: 0.5
        sweeps:
          description: >-
            CDISC: the number of Jacobi sweeps (the most, with "epsilon").
          type: integer
          minimum: 1
          maximum: 100000
          default: 100
        param:
          description: >-
            CDISC: interpolate in "x" (as CDISC does) or in "t" = x^abar
            (abar 1/2 is Campbell's t = sqrt(x)).
          type: string
          enum: [x, t]
          default: x
        rescale_thickness:
          description: >-
            CDISC: after the sweeps, scale the surface about the LE line so
            that the point nearest each thickness station gets its
            thickness back (the paper's constrained CDISC run, Fig. 11).
            This moves points outside the segment too. Needs a station.
          x-req: R-RECIPE-003
          type: boolean
          default: false
        beta:
          description: Flatness bound that chooses k1. LE only.
          type: number
          exclusiveMinimum: 0
          default: 1.0
        delta:
          description: Minimum increase of y that chooses k2. LE only.
          type: number
          exclusiveMinimum: 0
          default: 0.001
        fix_le_point:
          description: Keep the LE point itself. LE only.
          type: boolean
          default: false
      additionalProperties: false
      allOf:
        - if:
            required: [surface]
            properties:
              surface:
                const: le
          then:
            properties:
              method:
                const: cfacs
              segment: false
              thickness: false
              knot_reduction: false
              tau0: false
              tau: false
              alpha_bar: false
              lambda: false
              sweeps: false
              param: false
              rescale_thickness: false
          else:
            properties:
              beta: false
              delta: false
              fix_le_point: false
        - if:
            required: [method]
            properties:
              method:
                const: cdisc
          then:
            properties:
              knot_reduction: false
              tau0: false
              tau: false
              thickness:
                properties:
                  mode: false
                  hold: false
            if:
              required: [rescale_thickness]
              properties:
                rescale_thickness:
                  const: true
            then:
              required: [thickness]
          else:
            required: [epsilon]
            properties:
              lambda: false
              sweeps: false
              param: false
              rescale_thickness: false
        - if:
            required: [method]
            properties:
              method:
                const: smoothing_spline
          then:
            properties:
              knot_reduction: false
              tau0: false
              tau: false
              thickness:
                properties:
                  mode: false
          else:
            properties:
              thickness:
                properties:
                  hold: false

    EpsilonRange:
      description: >-
        An epsilon given as an object: {"max": x} alone is an upper limit
        (RecipeStep.epsilon); with a target, {"min": a, "max": b} is the
        search range (either may be left out: 0.0005 and 0.5).
      type: object
      properties:
        min:
          type: number
          exclusiveMinimum: 0
          maximum: 100
        max:
          type: number
          exclusiveMinimum: 0
          maximum: 100
      additionalProperties: false
      minProperties: 1

    RecipeTarget:
      description: >-
        A curvature goal for a CFACS upper or lower step: the step finds
        the smallest epsilon in its search range whose result meets it
        (Step.target reports the search). Met by a result with at most
        "max_extrema" local extrema of the three-point curvature inside
        the segment (the step's curvature_extrema_after) and no extremum
        inside any "monotone" range [x_a, x_b] (chord positions, at most
        8 ranges). At least one of the two. The search: a geometric scan
        of the range upward (at most 7 points, neighbours at most a
        factor 4 apart when the range allows) that stops at the first
        point meeting the target, or at an epsilon_too_large step (a
        larger epsilon runs to the same result), then 4 bisections in log
        epsilon of the bracket [last failing, first meeting]: at most 11
        steps, deterministic. "Smallest" in this sense: every scan point
        below the chosen epsilon fails, and so does bracket_low, at most
        a factor 4^(1/16) = 1.09 below it; the count is not monotone in
        epsilon, so a smaller meeting epsilon between scan points is not
        excluded.
      x-req: R-RECIPE-011
      type: object
      properties:
        accept_bounds:
          description: >-
            A search that ends where the jump bounds stop the step
            (epsilon_too_large: no larger epsilon changes more) did all
            they allow and is met (Step.met) though the target is not
            (GoalSearch.at_bounds). Default false; the auto preset sets
            it.
          type: boolean
          default: false
        max_extrema:
          type: integer
          minimum: 0
          maximum: 100000
        monotone:
          type: array
          minItems: 1
          maxItems: 8
          items:
            type: array
            prefixItems:
              - type: number
                minimum: 0
                maximum: 1
              - type: number
                minimum: 0
                maximum: 1
            minItems: 2
            maxItems: 2
      additionalProperties: false
      minProperties: 1

    RecipeThickness:
      description: >-
        Thickness stations of an upper or lower step. At least one station
        is needed: a non-empty "at" or "max": true. CFACS and the
        smoothing spline hold the thickness there (the spline unless
        "hold" is false); CDISC reports it, and gives it back with the
        step's "rescale_thickness".
      type: object
      properties:
        at:
          description: Station x values, each strictly inside (0, 1), no repeats.
          type: array
          maxItems: 16
          uniqueItems: true
          items:
            type: number
            exclusiveMinimum: 0
            exclusiveMaximum: 1
        max:
          description: Also the station of maximum thickness.
          type: boolean
          default: false
        mode:
          description: >-
            CFACS only: "nearest" fixes the data point nearest each station
            (the paper); "exact" keeps the spline's value at the station.
          type: string
          enum: [nearest, exact]
          default: nearest
        hold:
          description: >-
            Smoothing spline only: hold the data point nearest each station
            (as CFACS's "nearest"); false only reports the thickness there.
          type: boolean
          default: true
      additionalProperties: false
      anyOf:
        - required: [at]
          properties:
            at:
              minItems: 1
        - required: [max]
          properties:
            max:
              const: true

    ResultDocument:
      description: >-
        The result of a run, the same for the command line and the daemon.
        Numbers are written in shortest round-trip form; a value that is
        not finite is written as null where the schema allows null. The
        analysis document (`cfacs curvature`: the input analysed, no
        recipe) has no "steps", and its "after" values equal the "before"
        ones.
      type: object
      required: [airfoil, curvature, summary, warnings]
      properties:
        airfoil:
          $ref: '#/components/schemas/ResultAirfoil'
        steps:
          description: >-
            One entry per recipe step, in execution order. Absent from the
            analysis document.
          type: array
          items:
            $ref: '#/components/schemas/Step'
        curvature:
          $ref: '#/components/schemas/Curvature'
        summary:
          $ref: '#/components/schemas/Summary'
        warnings:
          description: >-
            Run-level warnings, each one sentence: "exact duplicate points
            were removed.", "the section was rotated to put the chord on the
            x axis (twisted or drooped input).", "at least one step did not
            reach its epsilon." (the last only when there are steps).
          type: array
          items:
            type: string
      additionalProperties: false

    ResultAirfoil:
      description: The smoothed geometry, in the caller's frame.
      type: object
      required: [name, upper, lower, coordinates, transform, removed_duplicates]
      properties:
        name:
          description: The airfoil's name; "" when none.
          type: string
        upper:
          description: The upper surface, LE -> TE.
          type: array
          items:
            $ref: '#/components/schemas/Point'
        lower:
          description: The lower surface, LE -> TE.
          type: array
          items:
            $ref: '#/components/schemas/Point'
        coordinates:
          description: >-
            Selig order: the upper surface TE -> LE, then the lower surface
            after the shared LE point.
          type: array
          items:
            $ref: '#/components/schemas/Point'
        transform:
          $ref: '#/components/schemas/Transform'
        removed_duplicates:
          description: Points dropped by normalization as exact duplicates.
          type: integer
          minimum: 0
      additionalProperties: false

    Transform:
      description: >-
        The normalization transform, caller frame -> normalized frame:
        translate by (dx, dy), rotate by rotation_rad, then scale. When no
        normalization was applied it is dx 0, dy 0, rotation_rad 0, scale 1.
      type: object
      required: [normalized, dx, dy, rotation_rad, scale]
      properties:
        normalized:
          description: Whether normalization was applied.
          type: boolean
        dx:
          description: Translation in x, applied first (minus the LE x).
          type: number
        dy:
          description: Translation in y, applied first (minus the LE y).
          type: number
        rotation_rad:
          description: Rotation in radians, counter-clockwise; 0 if the frame was kept.
          type: number
        scale:
          description: Uniform scale factor applied last (1 / chord).
          type: number
      additionalProperties: false

    Step:
      description: >-
        Every diagnostic of one step (method.md 4), computed the same way
        for every method so that steps compare. Indices are 1-based.
        "k1_lower", "k2_lower", "k1_upper" and "k2_upper" are present only
        for "le" steps, "cdisc" only for CDISC steps. A baseline step has
        no knot reduction (n0 null, n0_history empty); a CDISC step has no
        smoothing parameter (theta, one_minus_theta and rho null) and no
        QP (qp_solves and factorizations 0).
      type: object
      required:
        - surface
        - method
        - outcome
        - reached
        - n
        - n1
        - n2
        - alpha_bar
        - theta
        - one_minus_theta
        - rho
        - n0
        - epsilon_target
        - epsilon_achieved
        - max_abs_change
        - rms_change
        - roughness_before
        - roughness_after
        - curvature_extrema_before
        - curvature_extrema_after
        - curvature_sign_changes_before
        - curvature_sign_changes_after
        - active_bounds
        - thickness_constraint
        - thickness
        - n0_history
        - qp_solves
        - factorizations
        - elapsed_ms
        - warnings
      properties:
        surface:
          type: string
          enum: [upper, lower, le]
        method:
          description: The method that ran the step (RecipeStep.method).
          type: string
          enum: [cfacs, smoothing_spline, cdisc]
        outcome:
          description: >-
            How the epsilon search ended: reached (|E/epsilon - 1| <= 1e-6),
            epsilon_too_large (even theta -> 0 gives E < epsilon),
            epsilon_too_small (knot reduction alone exceeds epsilon; for
            the smoothing spline: the least-squares limit, rho -> infinity,
            still exceeds it), no_free_point (LE step: the section has no
            free point; upper/lower step: the segment maps to no free
            point, the surface is kept), search_limit (QP budget or time
            limit hit first),
            accuracy_limit (E could not be resolved to 1e-6 on this data:
            its QPs, with nearly every jump bound binding, are solved to
            about 1e-4 of E; the closest checked solution is returned).
            CDISC: reached when a target epsilon was reached within the
            sweeps (or there was none), epsilon_too_large otherwise.
          type: string
          enum: [reached, epsilon_too_large, epsilon_too_small, no_free_point, search_limit, accuracy_limit]
        reached:
          description: outcome is "reached".
          type: boolean
        epsilon_kind:
          description: >-
            How the recipe meant the step's epsilon: exact (a number),
            limit ({"max": x}) or search (a target).
          type: string
          enum: [exact, limit, search]
        epsilon_limit:
          description: >-
            Limit steps only: the limit ({"max": x}). epsilon_target is the
            epsilon the step ran with: the limit, or when E ended above it
            (accuracy_limit), the first of 0.9, 0.7, 0.5 and 0.25 times the
            limit whose result kept within it (limit_retries runs again;
            when none did, the run at the limit is reported).
          type: number
        limit_retries:
          description: Limit steps only (see epsilon_limit).
          type: integer
        met:
          description: >-
            The step did what its recipe asked: an exact epsilon reached;
            an upper limit kept (E at most the limit, 1e-3 relative
            allowed for the core's resolution of E: reached,
            epsilon_too_large, no_free_point, or any other outcome within
            it); a target met. A run whose steps are all met is a
            success (CLI exit 0).
          x-req: R-RECIPE-012
          type: boolean
        remedy:
          description: >-
            Present when met is false: one sentence naming what the user
            can change (the CLI prints it on stderr with exit 1).
          type: string
        target:
          $ref: '#/components/schemas/GoalSearch'
        n:
          description: Points in the smoothed data set.
          type: integer
        n1:
          description: First point of the segment (fixed outside).
          type: integer
        n2:
          description: Last point of the segment (fixed outside).
          type: integer
        alpha_bar:
          description: Parameterization exponent (1 for LE steps).
          type: [number, 'null']
        theta:
          description: Smoothing parameter.
          type: [number, 'null']
        one_minus_theta:
          description: 1 - theta, accurate near theta = 1.
          type: [number, 'null']
        rho:
          description: >-
            theta / (1 - theta); for the smoothing spline the weight of the
            fit against the integral of f''^2 (Eq. 1).
          type: [number, 'null']
        n0:
          description: First reduced jump row; null when none.
          type: [integer, 'null']
          minimum: 1
        epsilon_target:
          description: The requested epsilon; null for a CDISC step without one.
          type: [number, 'null']
        epsilon_achieved:
          description: E of the result, 100 |v - y| / sqrt(n).
          type: [number, 'null']
        max_abs_change:
          type: [number, 'null']
        rms_change:
          type: [number, 'null']
        roughness_before:
          type: [number, 'null']
        roughness_after:
          type: [number, 'null']
        curvature_extrema_before:
          type: integer
        curvature_extrema_after:
          type: integer
        curvature_sign_changes_before:
          type: integer
        curvature_sign_changes_after:
          type: integer
        active_bounds:
          type: integer
        thickness_constraint:
          description: >-
            What the step did at its thickness stations: none (no station),
            held (the nearest point fixed: CFACS "nearest", the smoothing
            spline's "hold"), exact (CFACS "exact"), rescaled (CDISC's
            rescaling), reported (stations only measured).
          type: string
          enum: [none, held, exact, rescaled, reported]
        thickness:
          description: The thickness stations, with thickness before and after.
          type: array
          maxItems: 17
          items:
            $ref: '#/components/schemas/ThicknessStation'
        n0_history:
          description: The n0 values tried by the knot reduction search.
          type: array
          items:
            $ref: '#/components/schemas/N0Try'
        k1_lower:
          description: LE steps only.
          type: integer
        k2_lower:
          description: LE steps only.
          type: integer
        k1_upper:
          description: LE steps only.
          type: integer
        k2_upper:
          description: LE steps only.
          type: integer
        cdisc:
          $ref: '#/components/schemas/CdiscStep'
        qp_solves:
          description: >-
            QPs solved (for the smoothing spline: the values of rho tried).
          type: integer
        factorizations:
          type: integer
        elapsed_ms:
          type: [number, 'null']
        warnings:
          description: >-
            Step warnings, each one sentence: "alpha_bar undefined from
            points 2 and 3; 1/2 used.", "knot reduction found no n0 meeting
            0.05 epsilon; none used.", "LE section: k1 >= k2 - 4 on a
            surface (the paper advises k1 < k2 - 4).", "a thickness station
            fell on a point that was already fixed."
          type: array
          items:
            type: string
      additionalProperties: false
      if:
        required: [surface]
        properties:
          surface:
            const: le
      then:
        required: [k1_lower, k2_lower, k1_upper, k2_upper]
      else:
        not:
          anyOf:
            - required: [k1_lower]
            - required: [k2_lower]
            - required: [k1_upper]
            - required: [k2_upper]
      dependentSchemas:
        cdisc:
          required: [method]
          properties:
            method:
              const: cdisc
      anyOf:
        - required: [cdisc]
        - properties:
            method:
              enum: [cfacs, smoothing_spline]

    GoalSearch:
      description: >-
        The search of a step with a target (RecipeTarget): the target,
        the range, the outcome, the epsilon chosen (the step's other
        members describe the evaluation at it) and every evaluation in
        the order run.
      type: object
      required: [max_extrema, monotone, epsilon_min, epsilon_max, accept_bounds, outcome, at_bounds, epsilon, bracket_low, evaluations]
      properties:
        accept_bounds:
          description: The target's accept_bounds.
          type: boolean
        at_bounds:
          description: >-
            Not met, and the search ended where the jump bounds stop the
            step (an epsilon_too_large evaluation): no larger epsilon
            changes more.
          type: boolean
        max_extrema:
          type: [integer, 'null']
        monotone:
          type: array
          items:
            type: array
            items:
              type: number
        epsilon_min:
          type: number
        epsilon_max:
          type: number
        outcome:
          description: >-
            target_met, or target_unreachable (no epsilon tried meets the
            target; epsilon is then the best one: fewest extrema above the
            count plus extrema in monotone ranges, then the smallest).
          type: string
          enum: [target_met, target_unreachable]
        epsilon:
          description: The epsilon chosen (null when nothing ran).
          type: [number, 'null']
        bracket_low:
          description: >-
            When met above epsilon_min: the largest epsilon tried below
            the chosen one, which fails (the resolution); else null.
          type: [number, 'null']
        evaluations:
          type: array
          items:
            $ref: '#/components/schemas/GoalEvaluation'

    GoalEvaluation:
      description: >-
        One step of a search: the step run at one epsilon, with the
        counts the target is judged by.
      type: object
      required: [epsilon, outcome, epsilon_achieved, curvature_extrema, monotone_extrema, meets]
      properties:
        epsilon:
          type: number
        outcome:
          type: string
          enum: [reached, epsilon_too_large, epsilon_too_small, no_free_point, search_limit, accuracy_limit]
        epsilon_achieved:
          type: [number, 'null']
        curvature_extrema:
          description: Curvature extrema in the segment (as the step counts them).
          type: integer
        monotone_extrema:
          description: Curvature extrema inside the target's monotone ranges.
          type: integer
        meets:
          type: boolean

    CdiscStep:
      description: >-
        What only a CDISC step reports: its parameters, the sweeps run
        (fewer than sweeps_limit on an early stop at stop_epsilon), E after
        the sweeps and before any rescaling, and the rescaling's factors.
      type: object
      required: [lambda, sweeps_limit, sweeps, param, stop_epsilon, epsilon_smoothed, rescaled, scale]
      properties:
        lambda:
          description: Weight of the old value per sweep.
          type: [number, 'null']
        sweeps_limit:
          description: The step's "sweeps".
          type: integer
        sweeps:
          description: Sweeps run.
          type: integer
        param:
          description: Interpolation variable.
          type: string
          enum: [x, t]
        stop_epsilon:
          description: The early-stop target; null when all sweeps run.
          type: [number, 'null']
        epsilon_smoothed:
          description: E after the sweeps, before rescaling.
          type: [number, 'null']
        rescaled:
          description: Whether the thickness was given back by scaling.
          type: boolean
        scale:
          description: >-
            The scale factors s_k at the points nearest the stations (in
            rising index); y_i <- y_LE + s(x_i) (y_i - y_LE) with s
            piecewise linear between them, constant ahead of the first and
            falling to 1 at the TE. Empty without rescaling.
          type: array
          maxItems: 17
          items:
            $ref: '#/components/schemas/CdiscScale'
      additionalProperties: false

    CdiscScale:
      type: object
      required: [index, factor]
      properties:
        index:
          description: The scaled point, 1-based on the surface.
          type: integer
        factor:
          description: Its scale factor.
          type: [number, 'null']
      additionalProperties: false

    ThicknessStation:
      type: object
      required: [station, before, after]
      properties:
        station:
          description: The station's x.
          type: [number, 'null']
        before:
          description: Thickness there before the step.
          type: [number, 'null']
        after:
          description: Thickness there after the step.
          type: [number, 'null']
      additionalProperties: false

    N0Try:
      type: object
      required: [n0, min_error, lower_bound]
      properties:
        n0:
          type: integer
        min_error:
          type: [number, 'null']
        lower_bound:
          description: >-
            true when min_error is the minimum of the relaxation without the
            jump bounds (a lower bound that already exceeds 0.05 epsilon, so
            the exact minimum was not needed); false when it is exact.
          type: boolean
      additionalProperties: false

    Curvature:
      description: >-
        Curvature per surface, in the normalized frame (x from 0 at the LE
        to about 1), one entry per point.
      type: object
      required: [upper, lower]
      properties:
        upper:
          $ref: '#/components/schemas/SurfaceCurvature'
        lower:
          $ref: '#/components/schemas/SurfaceCurvature'
      additionalProperties: false

    SurfaceCurvature:
      description: >-
        Arrays of equal length, one entry per point of the surface, LE ->
        TE. Three-point curvature holds the LE value (circle through lower
        point 2, the LE and upper point 2) at index 0 and null at the TE;
        analytic curvature of the spline representation is null at the LE.
      type: object
      required: [x, before, after, analytic_before, analytic_after]
      properties:
        x:
          description: The points' x after smoothing (normalized frame).
          type: array
          items:
            type: number
        before:
          description: Three-point curvature of the input.
          type: array
          items:
            type: [number, 'null']
        after:
          description: Three-point curvature of the result.
          type: array
          items:
            type: [number, 'null']
        analytic_before:
          description: Analytic curvature of the input's spline.
          type: array
          items:
            type: [number, 'null']
        analytic_after:
          description: Analytic curvature of the result's spline.
          type: array
          items:
            type: [number, 'null']
      additionalProperties: false

    Summary:
      description: Geometry of the section before and after smoothing.
      type: object
      required: [before, after, max_abs_change]
      properties:
        before:
          $ref: '#/components/schemas/GeometrySummary'
        after:
          $ref: '#/components/schemas/GeometrySummary'
        max_abs_change:
          description: Largest point displacement (normalized frame).
          type: [number, 'null']
      additionalProperties: false

    GeometrySummary:
      description: >-
        Section geometry of the data the steps ran on; lengths in chords
        when normalized.
      type: object
      required:
        - max_thickness
        - max_thickness_x
        - max_camber
        - max_camber_x
        - le_radius
        - te_thickness
        - te_angle_deg
        - area
      properties:
        max_thickness:
          description: Maximum of y_upper(x) - y_lower(x).
          type: [number, 'null']
        max_thickness_x:
          description: The x where it occurs.
          type: [number, 'null']
        max_camber:
          description: Maximum camber, (y_upper(x) + y_lower(x)) / 2.
          type: [number, 'null']
        max_camber_x:
          description: The x where it occurs.
          type: [number, 'null']
        le_radius:
          description: Radius of the circle through lower point 2, the LE and upper point 2.
          type: [number, 'null']
        te_thickness:
          description: Distance between the two last points.
          type: [number, 'null']
        te_angle_deg:
          description: Trailing-edge angle in degrees.
          type: [number, 'null']
        area:
          description: Shoelace area of the closed contour.
          type: [number, 'null']
      additionalProperties: false

    SeligText:
      description: >-
        The smoothed airfoil as a Selig file (`text/plain; charset=utf-8`):
        a title line holding the airfoil's name (left out when the name is
        empty; a name that would read back as numbers is written as a `# `
        comment), then one "x y" line per point, upper TE -> LE then lower
        LE -> TE, the LE point once. Numbers are in shortest round-trip
        form, as in the result document ("1", "0.99", "-0.0062999047799045926",
        "1.5e-07"), so the text reads back to the same doubles. Lines end
        in "\n".
      type: string
      pattern: '^([^\n]*\n)?(-?(0|[1-9][0-9]*)(\.[0-9]*[1-9])?(e[-+][0-9]{2,3})? -?(0|[1-9][0-9]*)(\.[0-9]*[1-9])?(e[-+][0-9]{2,3})?\n)+$'

    SmoothRequest:
      description: >-
        The body of POST /v1/smooth. Unknown and repeated members are
        field errors.
      x-req: R-SMOOTH-005
      type: object
      required: [airfoil]
      properties:
        airfoil:
          $ref: '#/components/schemas/AirfoilInput'
        recipe:
          description: 'The recipe; {"preset": "cleanup"} when left out.'
          $ref: '#/components/schemas/Recipe'
      additionalProperties: false

    CurvatureRequest:
      description: >-
        The body of POST /v1/curvature: the airfoil only ("recipe" too is
        a field error). Unknown and repeated members are field errors.
      x-req: R-CURV-002
      type: object
      required: [airfoil]
      properties:
        airfoil:
          $ref: '#/components/schemas/AirfoilInput'
      additionalProperties: false

    CompareRequest:
      description: >-
        The body of POST /v1/compare (and of `cfacs compare --request`,
        where "airfoil" is left out when the command's INPUT gives it).
        Unknown and repeated members are field errors.
      x-req: R-CMP-002
      type: object
      required: [airfoil, step]
      properties:
        airfoil:
          $ref: '#/components/schemas/AirfoilInput'
        step:
          $ref: '#/components/schemas/CompareStep'
        methods:
          description: >-
            The methods to run, in this order, each at most once; default
            all three.
          type: array
          minItems: 1
          maxItems: 3
          uniqueItems: true
          items:
            type: string
            enum: [cfacs, smoothing_spline, cdisc]
          default: [cfacs, smoothing_spline, cdisc]
      additionalProperties: false

    CompareStep:
      description: >-
        The step every method runs, on one surface. CFACS runs it as a
        recipe step (thickness held at the nearest points, the given knot
        reduction); the smoothing spline with the same segment, epsilon
        and held stations; CDISC with epsilon as its early-stop target (so
        the tolerance is comparable: it stops at the first sweep whose E
        reaches epsilon) and, when there are stations, its thickness
        rescaling (the paper's constrained CDISC, Fig. 11). Unknown and
        repeated fields are rejected. In a comparison document it is
        written back with every member that has a value.
      x-req: R-CMP-003
      type: object
      required: [surface]
      properties:
        surface:
          description: The surface every method smooths.
          type: string
          enum: [upper, lower]
        epsilon:
          description: >-
            The shared target E, in percent of chord (required without a
            "target"). With a "target", the search range {"min", "max"}
            (RecipeStep.epsilon) of CFACS's search; every method then runs
            at the epsilon it chose (CompareDocument.search).
          type: [number, object]
          oneOf:
            - type: number
              exclusiveMinimum: 0
              maximum: 100
            -
              $ref: '#/components/schemas/EpsilonRange'
        target:
          $ref: '#/components/schemas/RecipeTarget'
        segment:
          description: The chord segment [x_start, x_end], as in RecipeStep.
          type: array
          prefixItems:
            - type: number
              minimum: 0
              maximum: 1
            - type: number
              minimum: 0
              maximum: 1
          minItems: 2
          maxItems: 2
          default: [0, 1]
        thickness:
          $ref: '#/components/schemas/CompareStations'
        knot_reduction:
          description: CFACS's knot reduction, as in RecipeStep.
          type: [string, integer]
          oneOf:
            - type: string
              enum: [auto, 'off']
            - type: integer
              minimum: 1
              maximum: 99996
          default: auto
        cdisc:
          $ref: '#/components/schemas/CompareCdisc'
      additionalProperties: false

    CompareStations:
      description: >-
        Thickness stations of a comparison step; at least one (a non-empty
        "at" or "max": true).
      type: object
      properties:
        at:
          description: Station x values, each strictly inside (0, 1), no repeats.
          type: array
          maxItems: 16
          uniqueItems: true
          items:
            type: number
            exclusiveMinimum: 0
            exclusiveMaximum: 1
        max:
          description: Also the station of maximum thickness.
          type: boolean
          default: false
      additionalProperties: false
      anyOf:
        - required: [at]
          properties:
            at:
              minItems: 1
        - required: [max]
          properties:
            max:
              const: true

    CompareCdisc:
      description: CDISC's parameters in a comparison.
      type: object
      properties:
        lambda:
          description: Weight of the old value per sweep, in (0, 1].
          type: number
          exclusiveMinimum: 0
          maximum: 1
          default: 0.5
        sweeps:
          description: >-
            The most sweeps; the default is high enough for the early stop
            at epsilon to end the run.
          type: integer
          minimum: 1
          maximum: 100000
          default: 10000
        param:
          description: Interpolate in "x" or in "t" = x^abar.
          type: string
          enum: [x, t]
          default: x
      additionalProperties: false

    CompareDocument:
      description: >-
        One step description run by every method, side by side. Curvature
        (the "curvature" arrays, the bias, the extrema and the blending)
        is the analytic curvature of the representation x = t^(1/abar),
        y = f(t) at the data points (method.md 4), as in the result
        document's analytic arrays; "curvature_three_point" arrays hold
        the three-point curvature. Arrays are of the treated surface in
        the normalized frame, LE -> TE, non-finite values as null.
      x-req: R-CMP-004
      type: object
      required: [airfoil, step, curvature, regions, methods, warnings]
      properties:
        airfoil:
          $ref: '#/components/schemas/CompareAirfoil'
        step:
          $ref: '#/components/schemas/CompareStep'
        search:
          $ref: '#/components/schemas/GoalSearch'
        curvature:
          description: The curvature the measures use.
          type: string
          const: analytic
        regions:
          description: >-
            The chord regions of the curvature bias: le [0, 0.05),
            midchord [0.05, 0.8), te [0.8, 1] (normalized x).
          type: array
          minItems: 3
          maxItems: 3
          items:
            $ref: '#/components/schemas/CompareRegion'
        methods:
          description: One entry per method, in the request's order.
          type: array
          minItems: 1
          maxItems: 3
          items:
            $ref: '#/components/schemas/CompareMethod'
        warnings:
          description: >-
            Each one sentence: "exact duplicate points were removed.", "the
            section was rotated ...", "at least one method did not reach
            epsilon (see its step's outcome)."
          type: array
          items:
            type: string
      additionalProperties: false

    CompareAirfoil:
      description: The treated surface before smoothing (normalized frame).
      type: object
      required: [name, surface, n, normalized, x, y, curvature, curvature_three_point]
      properties:
        name:
          description: The airfoil's name; "" when none.
          type: string
        surface:
          type: string
          enum: [upper, lower]
        n:
          description: Points of the surface.
          type: integer
        normalized:
          description: Whether normalization was applied.
          type: boolean
        x:
          type: array
          items:
            type: [number, 'null']
        y:
          type: array
          items:
            type: [number, 'null']
        curvature:
          description: Analytic curvature (null at the LE).
          type: array
          items:
            type: [number, 'null']
        curvature_three_point:
          description: Three-point curvature (LE value at 0, null at the TE).
          type: array
          items:
            type: [number, 'null']
      additionalProperties: false

    CompareRegion:
      type: object
      required: [name, x_from, x_to]
      properties:
        name:
          type: string
          enum: [le, midchord, te]
        x_from:
          description: First x of the region (included).
          type: number
        x_to:
          description: Last x (excluded, except 1 for te).
          type: number
      additionalProperties: false

    CompareMethod:
      description: >-
        One method's run and its measures. "step" is the Step of the
        result document. "thickness" and "max_thickness" give the changes
        at the stations and of the maximum thickness; "y" and the
        curvature arrays are the treated surface after the step.
      x-req: R-CMP-005
      type: object
      required:
        - method
        - step
        - geometry
        - curvature_bias
        - curvature_extrema
        - blending
        - thickness
        - max_thickness
        - elapsed_ms
        - y
        - curvature
        - curvature_three_point
      properties:
        method:
          type: string
          enum: [cfacs, smoothing_spline, cdisc]
        step:
          $ref: '#/components/schemas/Step'
        geometry:
          $ref: '#/components/schemas/CompareGeometry'
        curvature_bias:
          description: One entry per region, in the order of "regions".
          type: array
          minItems: 3
          maxItems: 3
          items:
            $ref: '#/components/schemas/CompareBias'
        curvature_extrema:
          $ref: '#/components/schemas/CompareExtrema'
        blending:
          description: >-
            The segment ends that lie inside the surface (none for a
            full-chord step).
          type: array
          maxItems: 2
          items:
            $ref: '#/components/schemas/CompareBlend'
        thickness:
          description: The step's thickness stations.
          type: array
          maxItems: 17
          items:
            $ref: '#/components/schemas/CompareStationChange'
        max_thickness:
          $ref: '#/components/schemas/CompareMaxThickness'
        elapsed_ms:
          description: Wall time of the step.
          type: [number, 'null']
        y:
          type: array
          items:
            type: [number, 'null']
        curvature:
          description: Analytic curvature after the step.
          type: array
          items:
            type: [number, 'null']
        curvature_three_point:
          description: Three-point curvature after the step.
          type: array
          items:
            type: [number, 'null']
      additionalProperties: false

    CompareGeometry:
      description: The change of the treated surface.
      type: object
      required: [max_abs_change, rms_change, max_displacement]
      properties:
        max_abs_change:
          description: max |v - y| over the surface.
          type: [number, 'null']
        rms_change:
          description: Root mean square of v - y over all n points.
          type: [number, 'null']
        max_displacement:
          description: Largest point displacement of the airfoil.
          type: [number, 'null']
      additionalProperties: false

    CompareBias:
      description: >-
        The curvature bias over one region: the change kappa_after -
        kappa_before at the points of the region with finite curvature
        before and after.
      x-req: R-CMP-006
      type: object
      required: [region, points, mean_change, rms_change]
      properties:
        region:
          type: string
          enum: [le, midchord, te]
        points:
          description: Points counted.
          type: integer
        mean_change:
          description: The mean signed change (the bias); null without points.
          type: [number, 'null']
        rms_change:
          description: Root mean square change; null without points.
          type: [number, 'null']
      additionalProperties: false

    CompareExtrema:
      description: >-
        Local extrema of the analytic curvature (plateaus skipped) over the
        whole surface (points 2 to n) and over the segment (n1 to n2), before
        and after the step.
      type: object
      required: [surface_before, surface_after, segment_before, segment_after]
      properties:
        surface_before:
          type: integer
        surface_after:
          type: integer
        segment_before:
          type: integer
        segment_after:
          type: integer
      additionalProperties: false

    CompareBlend:
      description: >-
        Blending at one segment end: the total variation sum |kappa_{i+1}
        - kappa_i| of the curvature over the four points around the
        junction of the fixed and the free part (1-based, n1 and n2 the
        last fixed points): start n1-1 .. n1+2, end n2-2 .. n2+1. A bump
        at the junction adds twice its height. Written only when the
        window lies inside the surface (not the LE point).
      x-req: R-CMP-007
      type: object
      required: [end, index, x, from, to, before, after]
      properties:
        end:
          type: string
          enum: [start, end]
        index:
          description: n1 (start) or n2 (end), 1-based.
          type: integer
        x:
          description: x of that point.
          type: [number, 'null']
        from:
          description: First point of the window (1-based).
          type: integer
        to:
          description: Last point of the window (1-based).
          type: integer
        before:
          description: Total variation before the step.
          type: [number, 'null']
        after:
          description: Total variation after the step.
          type: [number, 'null']
      additionalProperties: false

    CompareStationChange:
      type: object
      required: [station, before, after, change]
      properties:
        station:
          description: The station's x.
          type: [number, 'null']
        before:
          description: Thickness there before the step.
          type: [number, 'null']
        after:
          description: Thickness there after the step.
          type: [number, 'null']
        change:
          description: after - before.
          type: [number, 'null']
      additionalProperties: false

    CompareMaxThickness:
      description: The airfoil's maximum thickness before and after the step.
      type: object
      required: [before, after, change]
      properties:
        before:
          type: [number, 'null']
        after:
          type: [number, 'null']
        change:
          description: after - before.
          type: [number, 'null']
      additionalProperties: false

    JobRequest:
      description: >-
        The body of POST /v1/jobs, in one of three forms: one recipe (one
        variant); "variants", a trade study of one variant per recipe (1 to
        1000); or a base "recipe" with a "sweep" (see JobSweep). "name" is
        an optional label in all three. Unknown and repeated members are
        field errors; more than 1000 variants in all is 413
        limit-exceeded.
      x-req: R-JOB-002
      type: object
      properties:
        airfoil:
          $ref: '#/components/schemas/AirfoilInput'
        recipe:
          $ref: '#/components/schemas/Recipe'
        variants:
          description: One variant per recipe, in this order.
          type: array
          minItems: 1
          maxItems: 1000
          items:
            $ref: '#/components/schemas/Recipe'
        sweep:
          $ref: '#/components/schemas/JobSweep'
        name:
          description: A label for the job; at most 200 bytes of UTF-8.
          type: string
          maxLength: 200
      additionalProperties: false
      oneOf:
        - title: one recipe
          required: [airfoil, recipe]
          not:
            anyOf:
              - required: [variants]
              - required: [sweep]
        - title: variants
          required: [airfoil, variants]
          not:
            anyOf:
              - required: [recipe]
              - required: [sweep]
        - title: sweep
          required: [airfoil, recipe, sweep]
          not:
            required: [variants]

    JobSweep:
      description: >-
        A sweep over the base recipe. Each key is an RFC 6901 pointer into
        the recipe ("/steps/0/epsilon") that names an existing member or
        array element of the base recipe, or a member to add to an existing
        object; each value is the non-empty list of values to put there.
        The variants are the Cartesian product of the lists, the first key
        varying slowest (keys in document order); each variant's recipe
        must then be valid. At most 16 keys and 1000 variants in all.
      x-req: R-JOB-003
      type: object
      maxProperties: 16
      propertyNames:
        $ref: '#/components/schemas/JsonPointer'
      additionalProperties:
        type: array
        minItems: 1

    JsonPointer:
      description: A non-empty RFC 6901 JSON pointer.
      type: string
      pattern: '^(/([^~/]|~[01])*)+$'

    JobState:
      description: >-
        queued: no variant started; running: some variant started, not all
        finished; succeeded: every variant finished and at least one
        succeeded; failed: every variant failed; cancelled: cancelled
        before every variant finished.
      x-req: R-JOB-011
      type: string
      enum: [queued, running, succeeded, failed, cancelled]

    VariantState:
      description: >-
        queued: waiting for a worker; running: being run; succeeded: its
        result document is stored; failed: its error is stored; cancelled:
        its job was cancelled before it finished.
      type: string
      enum: [queued, running, succeeded, failed, cancelled]

    Timestamp:
      description: An RFC 3339 UTC time with milliseconds.
      type: string
      format: date-time
      pattern: '^[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9]{2}:[0-9]{2}:[0-9]{2}\.[0-9]{3}Z$'

    Job:
      description: >-
        A job: one request, one or more variants (one recipe each). The
        times are null until set: started_at when the first variant is
        claimed, finished_at when the last one finishes or the job is
        cancelled, expires_at (finished_at plus the retention time,
        `--retention`, default 7 days) at the same moment; after
        expires_at the job is purged and its routes answer 404.
      x-req: R-JOB-012
      type: object
      required:
        - id
        - name
        - state
        - progress
        - created_at
        - started_at
        - finished_at
        - expires_at
        - links
      properties:
        id:
          description: '"j-" and 32 lower-case hex digits.'
          type: string
          pattern: '^j-[0-9a-f]{32}$'
        name:
          description: The request's "name"; "" when none.
          type: string
          maxLength: 200
        state:
          $ref: '#/components/schemas/JobState'
        progress:
          $ref: '#/components/schemas/JobProgress'
        created_at:
          $ref: '#/components/schemas/Timestamp'
        started_at:
          oneOf:
            - $ref: '#/components/schemas/Timestamp'
            - type: 'null'
        finished_at:
          oneOf:
            - $ref: '#/components/schemas/Timestamp'
            - type: 'null'
        expires_at:
          oneOf:
            - $ref: '#/components/schemas/Timestamp'
            - type: 'null'
        links:
          $ref: '#/components/schemas/JobLinks'
      additionalProperties: false
      allOf:
        - if:
            properties:
              state:
                const: queued
          then:
            properties:
              started_at:
                type: 'null'
        - if:
            properties:
              state:
                enum: [queued, running]
          then:
            properties:
              finished_at:
                type: 'null'
              expires_at:
                type: 'null'
          else:
            properties:
              finished_at:
                type: string
              expires_at:
                type: string
        - if:
            properties:
              state:
                enum: [running, succeeded, failed]
          then:
            properties:
              started_at:
                type: string

    JobProgress:
      description: Variant counts; done counts every end state (cancelled too).
      type: object
      required: [total, done, succeeded, failed]
      properties:
        total:
          description: Variants of the job.
          type: integer
          minimum: 1
          maximum: 1000
        done:
          description: Variants finished, in any end state.
          type: integer
          minimum: 0
          maximum: 1000
        succeeded:
          description: Of those, succeeded.
          type: integer
          minimum: 0
          maximum: 1000
        failed:
          description: Of those, failed.
          type: integer
          minimum: 0
          maximum: 1000
      additionalProperties: false

    JobLinks:
      type: object
      required: [self, result]
      properties:
        self:
          description: The job, "/v1/jobs/ID".
          type: string
          pattern: '^/v1/jobs/j-[0-9a-f]{32}$'
        result:
          description: Its result table, "/v1/jobs/ID/result".
          type: string
          pattern: '^/v1/jobs/j-[0-9a-f]{32}/result$'
      additionalProperties: false

    JobList:
      description: >-
        One page of jobs, newest first (by created_at). next_cursor is the
        `cursor` of the next page, null on the last one.
      x-req: R-LIST-002
      type: object
      required: [jobs, next_cursor]
      properties:
        jobs:
          type: array
          maxItems: 200
          items:
            $ref: '#/components/schemas/Job'
        next_cursor:
          type: [string, 'null']
          minLength: 1
      additionalProperties: false

    ResultTable:
      description: >-
        A job and one row per variant, in variant order (row i is variant
        i), at any stage of the job.
      x-req: R-RESULT-002
      type: object
      required: [job, rows]
      properties:
        job:
          $ref: '#/components/schemas/Job'
        rows:
          type: array
          minItems: 1
          maxItems: 1000
          items:
            $ref: '#/components/schemas/ResultRow'
      additionalProperties: false

    ResultRow:
      description: >-
        One variant. A succeeded row has every member; any other row has
        only variant, state, parameters, document and error (its numbers
        are absent), and error is a Problem exactly when the variant
        failed.
      x-req: R-RESULT-003
      type: object
      required: [variant, state, parameters, document, error]
      properties:
        variant:
          description: 0-based index of the variant.
          type: integer
          minimum: 0
          maximum: 999
        state:
          $ref: '#/components/schemas/VariantState'
        parameters:
          description: >-
            The swept values of this variant, by pointer; an empty object
            for "variants" and single-recipe jobs.
          type: object
          propertyNames:
            $ref: '#/components/schemas/JsonPointer'
        all_reached:
          description: Every step reached its epsilon.
          type: boolean
        all_met:
          description: >-
            Every step did what its recipe asked (Step.met): the variant is
            a success in the sense of the CLI's exit 0.
          type: boolean
        max_change:
          description: Largest point displacement (normalized frame).
          type: [number, 'null']
        steps:
          description: The main diagnostics of each step, in order.
          type: array
          items:
            $ref: '#/components/schemas/ResultRowStep'
        document:
          description: The variant's result document, "/v1/jobs/ID/variants/K".
          type: string
          pattern: '^/v1/jobs/j-[0-9a-f]{32}/variants/[0-9]+$'
        error:
          description: The failed variant's error; null otherwise.
          oneOf:
            - $ref: '#/components/schemas/Problem'
            - type: 'null'
      additionalProperties: false
      if:
        properties:
          state:
            const: succeeded
      then:
        required: [all_reached, all_met, max_change, steps]
        properties:
          error:
            type: 'null'
      else:
        not:
          anyOf:
            - required: [all_reached]
            - required: [all_met]
            - required: [max_change]
            - required: [steps]
        if:
          properties:
            state:
              const: failed
        then:
          properties:
            error:
              type: object
        else:
          properties:
            error:
              type: 'null'

    ResultRowStep:
      description: The main diagnostics of one step (all of them are in Step).
      type: object
      required:
        - surface
        - method
        - outcome
        - epsilon_target
        - epsilon_achieved
        - max_abs_change
        - roughness_before
        - roughness_after
        - thickness
      properties:
        surface:
          type: string
          enum: [upper, lower, le]
        method:
          type: string
          enum: [cfacs, smoothing_spline, cdisc]
        outcome:
          type: string
          enum: [reached, epsilon_too_large, epsilon_too_small, no_free_point, search_limit, accuracy_limit]
        met:
          description: The step did what its recipe asked (Step.met).
          type: boolean
        target_outcome:
          description: >-
            Steps with a target only: GoalSearch.outcome (epsilon_target is
            then the epsilon the search chose).
          type: string
          enum: [target_met, target_unreachable]
        epsilon_target:
          type: [number, 'null']
        epsilon_achieved:
          type: [number, 'null']
        max_abs_change:
          type: [number, 'null']
        roughness_before:
          type: [number, 'null']
        roughness_after:
          type: [number, 'null']
        thickness:
          description: The thickness stations held by the step.
          type: array
          maxItems: 17
          items:
            $ref: '#/components/schemas/ResultRowThickness'
      additionalProperties: false

    ResultRowThickness:
      type: object
      required: [x, before, after]
      properties:
        x:
          description: The station's x.
          type: [number, 'null']
        before:
          description: Thickness there before the step.
          type: [number, 'null']
        after:
          description: Thickness there after the step.
          type: [number, 'null']
      additionalProperties: false

    Preset:
      type: object
      required: [name, description, steps]
      properties:
        name:
          description: The name a recipe's "preset" takes.
          type: string
          minLength: 1
        description:
          description: One sentence.
          type: string
        steps:
          description: The steps it stands for, every member written.
          type: array
          minItems: 1
          maxItems: 64
          items:
            $ref: '#/components/schemas/RecipeStep'
      additionalProperties: false

    Presets:
      description: Every preset, "cleanup" among them.
      x-req: R-PRESET-002
      type: object
      required: [presets]
      properties:
        presets:
          type: array
          minItems: 1
          contains:
            properties:
              name:
                const: cleanup
          items:
            $ref: '#/components/schemas/Preset'
      additionalProperties: false

    Health:
      description: >-
        A probe's answer: "ok" (live), "ready", "draining" (after SIGTERM)
        or "store_unavailable" (the job store fails).
      type: object
      required: [status]
      properties:
        status:
          type: string
          enum: [ok, ready, draining, store_unavailable]
      additionalProperties: false

    Problem:
      description: >-
        An RFC 9457 problem document (`application/problem+json`), the
        body of every error and the error of a failed variant. "type" is
        "urn:cfacs:problem:" and the kind; "title" is fixed per kind;
        "status" is the HTTP status of the kind (that of the response).
        "errors" is present (possibly empty) only for field errors: always
        for invalid-field, and for limit-exceeded when the limit was met
        in a field; it lists at most 64, and "errors_more", present with
        it, counts those left out.
      x-req: [R-ERR-001, R-ERR-003]
      type: object
      required: [type, title, status]
      properties:
        type:
          description: The kind of problem.
          type: string
          enum:
            - urn:cfacs:problem:invalid-json
            - urn:cfacs:problem:too-deep
            - urn:cfacs:problem:invalid-parameter
            - urn:cfacs:problem:not-found
            - urn:cfacs:problem:method-not-allowed
            - urn:cfacs:problem:not-acceptable
            - urn:cfacs:problem:conflict
            - urn:cfacs:problem:body-too-large
            - urn:cfacs:problem:limit-exceeded
            - urn:cfacs:problem:unsupported-media-type
            - urn:cfacs:problem:invalid-field
            - urn:cfacs:problem:unusable-geometry
            - urn:cfacs:problem:numerical-failure
            - urn:cfacs:problem:idempotency-key-reuse
            - urn:cfacs:problem:internal
            - urn:cfacs:problem:overloaded
            - urn:cfacs:problem:deadline-exceeded
            - urn:cfacs:problem:out-of-memory
            - urn:cfacs:problem:unavailable
            - urn:cfacs:problem:unauthorized
            - urn:cfacs:problem:forbidden
            - urn:cfacs:problem:misdirected-request
            - urn:cfacs:problem:bad-request
            - urn:cfacs:problem:not-implemented
        title:
          description: Short, fixed per kind ("Invalid field").
          type: string
          minLength: 1
        status:
          description: The HTTP status of the kind.
          type: integer
          minimum: 400
          maximum: 599
        detail:
          description: What went wrong in this case ("2 fields are invalid.").
          type: string
        instance:
          description: The path of the request ("/v1/smooth").
          type: string
        request_id:
          description: The request's id, as in its X-Request-Id header.
          type: string
          pattern: '^[A-Za-z0-9._-]{1,64}$'
        errors:
          description: The field errors, at most 64.
          type: array
          maxItems: 64
          items:
            $ref: '#/components/schemas/FieldError'
        errors_more:
          description: Field errors left out past the first 64.
          type: integer
          minimum: 0
      additionalProperties: false
      dependentRequired:
        errors: [errors_more]
        errors_more: [errors]
      allOf:
        - if:
            properties:
              type:
                const: urn:cfacs:problem:invalid-field
          then:
            required: [errors]
        - if:
            properties:
              type:
                not:
                  enum:
                    - urn:cfacs:problem:invalid-field
                    - urn:cfacs:problem:limit-exceeded
          then:
            not:
              required: [errors]

    FieldError:
      description: >-
        One field error of a request body. Every POST reports unknown and
        repeated members, and members of the wrong type or out of range,
        as field errors (422 invalid-field), all of them, not only the
        first.
      x-req: R-BODY-006
      type: object
      required: [pointer, message]
      properties:
        pointer:
          description: >-
            RFC 6901 pointer to the offending member in the request body
            ("/recipe/steps/0/epsilon"); "" for the body itself.
          type: string
        message:
          description: What is wrong with it ("must be a number greater than 0").
          type: string
      additionalProperties: false

    HttpProblem:
      description: >-
        A Problem as an error response carries it: with "instance" (the
        request's path) and "request_id" (the same as the response's
        X-Request-Id).
      x-req: R-ERR-002
      allOf:
        - $ref: '#/components/schemas/Problem'
      required: [instance, request_id]

    ConflictProblem:
      allOf:
        - $ref: '#/components/schemas/HttpProblem'
        - properties:
            type:
              const: urn:cfacs:problem:conflict
            status:
              const: 409

  requestBodies:
    Smooth:
      required: true
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/SmoothRequest'
    Curvature:
      required: true
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/CurvatureRequest'
    Job:
      required: true
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/JobRequest'
    Compare:
      required: true
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/CompareRequest'

  parameters:
    RequestId:
      name: X-Request-Id
      in: header
      required: false
      description: >-
        The caller's id for the request, echoed in the response's
        X-Request-Id and in problem documents when it is 1 to 64 characters
        of [A-Za-z0-9._-]; any other value is not an error, it is replaced
        by a generated id.
      schema:
        type: string
    IfNoneMatch:
      name: If-None-Match
      in: header
      required: false
      description: >-
        ETags of copies the client holds (or "*"); when one is the file's,
        the answer is 304 without a body.
      schema:
        type: string
    IdempotencyKey:
      name: Idempotency-Key
      in: header
      required: false
      description: >-
        1 to 128 printable ASCII characters (anything else is 400
        invalid-parameter). A repeated POST with the same key and the same
        body (compared after parsing, as canonical compact JSON, so
        whitespace does not matter) answers with the job the first one
        created: 202, the same Location, and `Idempotent-Replayed: true`;
        no new job is made. The same key with another body is 422
        idempotency-key-reuse. A key is kept as long as its job. Keys
        belong to the principal of the token: two principals using the
        same key never meet (neither a replay nor a 422).
      x-req: [R-JOB-004, R-AUTH-005]
      schema:
        type: string
        pattern: '^[\x20-\x7E]{1,128}$'
    JobId:
      name: id
      in: path
      required: true
      description: >-
        A job id as POST /v1/jobs returned it. An id of no stored job
        (never made, or purged after its retention) is 404 not-found.
      x-req: R-JOB-013
      schema:
        type: string
        pattern: '^j-[0-9a-f]{32}$'
    VariantIndex:
      name: k
      in: path
      required: true
      description: >-
        The 0-based index of a variant of the job; one that is not (out of
        range, not a number) is 404 not-found.
      x-req: R-VARIANT-003
      schema:
        type: integer
        minimum: 0
        maximum: 999
    Limit:
      name: limit
      in: query
      required: false
      description: Jobs per page, 1 to 200; anything else is 400 invalid-parameter.
      x-req: R-LIST-003
      schema:
        type: integer
        minimum: 1
        maximum: 200
        default: 20
    Cursor:
      name: cursor
      in: query
      required: false
      description: >-
        The opaque next_cursor of the previous page; one the daemon did not
        write is 400 invalid-parameter.
      x-req: R-LIST-004
      schema:
        type: string
        minLength: 1
    StateFilter:
      name: state
      in: query
      required: false
      description: >-
        Only jobs in this state; a value that is not a job state is 400
        invalid-parameter.
      x-req: R-LIST-005
      schema:
        $ref: '#/components/schemas/JobState'

  securitySchemes:
    bearerAuth:
      type: http
      scheme: bearer
      description: >-
        A token made by `cfacsd token new NAME --scopes LIST`
        (`cfacs_` and 64 hex digits: 256 random bits), sent as
        `Authorization: Bearer <token>`; never in a URL. The daemon's
        --tokens file holds only its SHA-256, with the principal and the
        scopes: smooth (the synchronous routes), jobs:submit (submit and
        cancel own jobs), jobs:read (list and read own jobs), metrics
        (/metrics) and admin (every scope, on every job). Jobs belong to
        the principal that submitted them; another principal's job
        answers 404.
      x-req: [R-AUTH-001, R-AUTH-003]
  headers:
    WWW-Authenticate:
      description: >-
        The Bearer challenge (RFC 6750): `Bearer realm="cfacs"`, with
        `error="invalid_token"` for a token no line of the file matches,
        or `error="insufficient_scope", scope="<needed>"` on 403.
      required: true
      schema:
        type: string
        pattern: '^Bearer realm="cfacs"'
    Strict-Transport-Security:
      description: >-
        `max-age=31536000` on every response when the daemon serves TLS
        (--tls-cert).
      x-req: R-TLS-001
      schema:
        type: string
        const: max-age=31536000
    X-Request-Id:
      description: >-
        The request's own X-Request-Id when it sent a valid one (1 to 64
        characters of [A-Za-z0-9._-]), otherwise a generated id of 32 hex
        digits. On every response.
      x-req: R-HTTP-001
      required: true
      schema:
        type: string
        pattern: '^[A-Za-z0-9._-]{1,64}$'
    Cache-Control:
      description: '`no-store`, on every response but the dashboard''s files.'
      x-req: R-HTTP-002
      required: true
      schema:
        type: string
        const: no-store
    Cache-Control-Static:
      description: >-
        `no-cache`: a client may keep the file but asks again each time
        (If-None-Match with the ETag), so a new daemon's files are seen at
        once.
      x-req: R-WEB-003
      required: true
      schema:
        type: string
        const: no-cache
    ETag:
      description: >-
        Strong validator of the file: the first 24 hex digits of its
        SHA-256, quoted.
      x-req: R-WEB-004
      required: true
      schema:
        type: string
        pattern: '^"[0-9a-f]{24}"$'
    Location:
      description: The job's path, "/v1/jobs/ID" (its links.self).
      required: true
      schema:
        type: string
        pattern: '^/v1/jobs/j-[0-9a-f]{32}$'
    Retry-After-Poll:
      description: Seconds to wait before polling the job; always 1.
      required: true
      schema:
        type: integer
        const: 1
    Retry-After:
      description: Seconds to wait before trying again.
      required: true
      schema:
        type: integer
        minimum: 0
    Idempotent-Replayed:
      description: >-
        `true` when the answer is the job of an earlier request with the
        same Idempotency-Key and body; absent otherwise.
      schema:
        type: string
        const: 'true'
    Allow:
      description: The methods the path has, comma-separated ("GET, DELETE, OPTIONS").
      required: true
      schema:
        type: string
        pattern: '^[A-Z]+(, *[A-Z]+)*$'
    Access-Control-Allow-Origin:
      description: >-
        The request's Origin, when it is in `--cors-origins` (or that list
        is `*`); absent otherwise. Sent on every response, with
        `Vary: Origin`.
      x-req: R-CORS-001
      schema:
        type: string
        minLength: 1
    Vary:
      description: '`Origin`, with Access-Control-Allow-Origin.'
      schema:
        type: string
    Access-Control-Allow-Methods:
      description: The methods of the path, for an allowed Origin.
      schema:
        type: string
    Access-Control-Allow-Headers:
      description: '`Authorization, Content-Type, Idempotency-Key, X-Request-Id`, for an allowed Origin.'
      schema:
        type: string
    Access-Control-Max-Age:
      description: '`600`, for an allowed Origin.'
      schema:
        type: integer
        const: 600

  responses:
    NotModified:
      description: >-
        If-None-Match named the file's ETag (or was "*"): no body; the
        client's copy is current.
      x-req: R-WEB-005
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        Cache-Control:
          $ref: '#/components/headers/Cache-Control-Static'
        ETag:
          $ref: '#/components/headers/ETag'
    Unauthorized:
      description: >-
        No `Authorization: Bearer` token, or one that no line of the
        --tokens file matches (unauthorized). Only with --tokens.
      x-req: R-AUTH-002
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        Cache-Control:
          $ref: '#/components/headers/Cache-Control'
        WWW-Authenticate:
          $ref: '#/components/headers/WWW-Authenticate'
      content:
        application/problem+json:
          schema:
            allOf:
              - $ref: '#/components/schemas/HttpProblem'
              - properties:
                  type:
                    const: urn:cfacs:problem:unauthorized
                  status:
                    const: 401
    Forbidden:
      description: >-
        A valid token whose principal lacks the operation's scope
        (forbidden).
      x-req: R-AUTH-004
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        Cache-Control:
          $ref: '#/components/headers/Cache-Control'
        WWW-Authenticate:
          $ref: '#/components/headers/WWW-Authenticate'
      content:
        application/problem+json:
          schema:
            allOf:
              - $ref: '#/components/schemas/HttpProblem'
              - properties:
                  type:
                    const: urn:cfacs:problem:forbidden
                  status:
                    const: 403
    Misdirected:
      description: >-
        The request's Host names neither the listen address, nor
        localhost on a loopback listen, nor a name of --allowed-hosts
        (misdirected-request): the defence against DNS rebinding, checked
        first, on every path and method.
      x-req: R-HOST-001
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        Cache-Control:
          $ref: '#/components/headers/Cache-Control'
      content:
        application/problem+json:
          schema:
            allOf:
              - $ref: '#/components/schemas/HttpProblem'
              - properties:
                  type:
                    const: urn:cfacs:problem:misdirected-request
                  status:
                    const: 421
    Preflight:
      description: >-
        A CORS preflight: OPTIONS on any path listed here answers 204 with
        no body. For an allowed Origin it also carries the allowed methods
        and headers (Authorization, Content-Type, Idempotency-Key,
        X-Request-Id) and
        Access-Control-Max-Age: 600.
      x-req: [R-HTTP-005, R-CORS-002]
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        Cache-Control:
          $ref: '#/components/headers/Cache-Control'
        Access-Control-Allow-Origin:
          $ref: '#/components/headers/Access-Control-Allow-Origin'
        Vary:
          $ref: '#/components/headers/Vary'
        Access-Control-Allow-Methods:
          $ref: '#/components/headers/Access-Control-Allow-Methods'
        Access-Control-Allow-Headers:
          $ref: '#/components/headers/Access-Control-Allow-Headers'
        Access-Control-Max-Age:
          $ref: '#/components/headers/Access-Control-Max-Age'
    BadBody:
      description: >-
        The body is not one JSON value (invalid-json), or its nesting is
        deeper than 32 (too-deep, checked before parsing).
      x-req: [R-BODY-004, R-BODY-005]
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        Cache-Control:
          $ref: '#/components/headers/Cache-Control'
      content:
        application/problem+json:
          schema:
            allOf:
              - $ref: '#/components/schemas/HttpProblem'
              - properties:
                  type:
                    enum:
                      - urn:cfacs:problem:invalid-json
                      - urn:cfacs:problem:too-deep
                  status:
                    const: 400
    BadParameter:
      description: A bad query parameter (invalid-parameter).
      x-req: R-LIST-006
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        Cache-Control:
          $ref: '#/components/headers/Cache-Control'
      content:
        application/problem+json:
          schema:
            allOf:
              - $ref: '#/components/schemas/HttpProblem'
              - properties:
                  type:
                    const: urn:cfacs:problem:invalid-parameter
                  status:
                    const: 400
    NotFound:
      description: >-
        No such job or variant, or (for any method) a path this file does
        not list.
      x-req: R-HTTP-003
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        Cache-Control:
          $ref: '#/components/headers/Cache-Control'
      content:
        application/problem+json:
          schema:
            allOf:
              - $ref: '#/components/schemas/HttpProblem'
              - properties:
                  type:
                    const: urn:cfacs:problem:not-found
                  status:
                    const: 404
    MethodNotAllowed:
      description: >-
        A path this file lists, with a method it does not list for it;
        Allow names the methods it has.
      x-req: R-HTTP-004
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        Cache-Control:
          $ref: '#/components/headers/Cache-Control'
        Allow:
          $ref: '#/components/headers/Allow'
      content:
        application/problem+json:
          schema:
            allOf:
              - $ref: '#/components/schemas/HttpProblem'
              - properties:
                  type:
                    const: urn:cfacs:problem:method-not-allowed
                  status:
                    const: 405
    PayloadTooLarge:
      description: >-
        body-too-large: a Content-Length above the body limit (default 16
        MiB) is refused before the body is read; a chunked body past the
        limit is read to its end and refused then (past 4 times the limit
        the connection is closed without an answer). limit-exceeded: a
        count limit
        (points, steps, variants) was exceeded.
      x-req: [R-BODY-002, R-BODY-003]
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        Cache-Control:
          $ref: '#/components/headers/Cache-Control'
      content:
        application/problem+json:
          schema:
            allOf:
              - $ref: '#/components/schemas/HttpProblem'
              - properties:
                  type:
                    enum:
                      - urn:cfacs:problem:body-too-large
                      - urn:cfacs:problem:limit-exceeded
                  status:
                    const: 413
    UnsupportedMediaType:
      description: >-
        A POST whose Content-Type is not application/json (parameters such
        as charset are allowed).
      x-req: R-BODY-001
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        Cache-Control:
          $ref: '#/components/headers/Cache-Control'
      content:
        application/problem+json:
          schema:
            allOf:
              - $ref: '#/components/schemas/HttpProblem'
              - properties:
                  type:
                    const: urn:cfacs:problem:unsupported-media-type
                  status:
                    const: 415
    RunUnprocessable:
      description: >-
        invalid-field: field errors, unknown and repeated members included,
        each in "errors" with its pointer; unusable-geometry: the method
        cannot use the airfoil (crossed surfaces, non-increasing x, ...);
        numerical-failure: the solver failed on this input.
      x-req: R-RUN-001
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        Cache-Control:
          $ref: '#/components/headers/Cache-Control'
      content:
        application/problem+json:
          schema:
            allOf:
              - $ref: '#/components/schemas/HttpProblem'
              - properties:
                  type:
                    enum:
                      - urn:cfacs:problem:invalid-field
                      - urn:cfacs:problem:unusable-geometry
                      - urn:cfacs:problem:numerical-failure
                  status:
                    const: 422
    Internal:
      description: A bug; the daemon's log has the request id.
      x-req: R-HTTP-006
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        Cache-Control:
          $ref: '#/components/headers/Cache-Control'
      content:
        application/problem+json:
          schema:
            allOf:
              - $ref: '#/components/schemas/HttpProblem'
              - properties:
                  type:
                    const: urn:cfacs:problem:internal
                  status:
                    const: 500
    ServiceUnavailable:
      description: >-
        overloaded: the work queue is full; deadline-exceeded: the request
        waited or ran past its deadline; out-of-memory: an allocation
        failed; unavailable: draining after SIGTERM, or the job store
        failed. Retry-After says when to try again.
      x-req: R-HTTP-007
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        Cache-Control:
          $ref: '#/components/headers/Cache-Control'
        Retry-After:
          $ref: '#/components/headers/Retry-After'
      content:
        application/problem+json:
          schema:
            allOf:
              - $ref: '#/components/schemas/HttpProblem'
              - properties:
                  type:
                    enum:
                      - urn:cfacs:problem:overloaded
                      - urn:cfacs:problem:deadline-exceeded
                      - urn:cfacs:problem:out-of-memory
                      - urn:cfacs:problem:unavailable
                  status:
                    const: 503
