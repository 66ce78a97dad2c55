# cfacs API description (OpenAPI 3.1, JSON Schema 2020-12).
#
# This file documents the JSON documents of the api/ layer under
# components/schemas: the airfoil input (api/airfoil_json.c), the smoothing
# recipe (api/recipe.c) and the result document (api/document.c). Every
# field is taken from that code; tests/api/test_openapi.c checks that the
# result schemas list exactly the members `cfacs smooth` writes.
#
# `paths` is empty on purpose: the daemon issue adds the paths (and the
# error responses).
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
    geometry summary.
paths: {}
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
        share that LE point and each needs 5 to 100000 points. Unknown
        fields are rejected, and so are repeated ones. Geometry checks
        (monotonic x, LE at the origin when "normalize" is false) are made
        by the normalization step, not by this schema.
      type: object
      properties:
        coordinates:
          description: >-
            One Selig contour. At least 9 points (5 per surface, sharing
            the LE) and at most 199999 (two full surfaces sharing the LE).
          type: array
          minItems: 9
          maxItems: 199999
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
        an upper full-chord step with epsilon 0.001, a lower full-chord
        step with 0.01 and an LE section step with 0.001, all else default.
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
          enum: [cleanup]
      additionalProperties: false
      oneOf:
        - required: [steps]
        - required: [preset]

    RecipeStep:
      description: >-
        One smoothing step: an upper or lower surface step (method.md 2) or
        an LE section step (method.md 3). "segment", "thickness",
        "knot_reduction", "tau0", "tau" and "alpha_bar" apply only to
        "upper" and "lower" steps; "beta", "delta" and "fix_le_point" only
        to "le" steps. Unknown and repeated fields are rejected.
      type: object
      required: [surface, epsilon]
      properties:
        surface:
          description: What the step treats.
          type: string
          enum: [upper, lower, le]
        epsilon:
          description: The target change, in percent of chord.
          type: number
          exclusiveMinimum: 0
          maximum: 100
        method:
          description: >-
            The smoothing method. The baselines "smoothing_spline" and
            "cdisc" are recognized but rejected as not available yet.
          type: string
          enum: [cfacs]
          default: cfacs
        segment:
          description: >-
            The chord segment [x_start, x_end] to smooth, each in [0, 1],
            x_start < x_end; points outside stay fixed. Upper/lower only.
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
            bound, n - 4, is checked against the data). Upper/lower only.
          oneOf:
            - type: string
              enum: [auto, 'off']
            - type: integer
              minimum: 1
              maximum: 99996
          default: auto
        tau0:
          description: Scaling of the paper's tau weights. Upper/lower only.
          type: number
          exclusiveMinimum: 0
          default: 1.0e-6
        tau:
          description: >-
            The weights: "paper" (Eq. 15) or "uniform" (all 1).
            Upper/lower only.
          type: string
          enum: [paper, uniform]
          default: paper
        alpha_bar:
          description: >-
            Overrides the parameterization exponent, which is otherwise
            derived from the data. Upper/lower only.
          type: number
          exclusiveMinimum: 0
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
      if:
        required: [surface]
        properties:
          surface:
            const: le
      then:
        properties:
          segment: false
          thickness: false
          knot_reduction: false
          tau0: false
          tau: false
          alpha_bar: false
      else:
        properties:
          beta: false
          delta: false
          fix_le_point: false

    RecipeThickness:
      description: >-
        Thickness stations to hold during an upper or lower step. At least
        one station is needed: a non-empty "at" or "max": true.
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
          description: Also hold the station of maximum thickness.
          type: boolean
          default: false
        mode:
          description: >-
            "nearest" fixes the data point nearest each station (the
            paper); "exact" keeps the spline's value at the station.
          type: string
          enum: [nearest, exact]
          default: nearest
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
        Every diagnostic of one step (method.md 4). Indices are 1-based.
        "k1_lower", "k2_lower", "k1_upper" and "k2_upper" are present only
        for "le" steps.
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
          type: string
          enum: [cfacs]
        outcome:
          description: >-
            How the epsilon search ended: reached (|E/epsilon - 1| <= 1e-6),
            epsilon_too_large (even theta -> 0 gives E < epsilon),
            epsilon_too_small (knot reduction alone exceeds epsilon),
            no_free_point (LE step: the section has no free point),
            search_limit (QP budget or time limit hit first).
          type: string
          enum: [reached, epsilon_too_large, epsilon_too_small, no_free_point, search_limit]
        reached:
          description: outcome is "reached".
          type: boolean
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
          description: theta / (1 - theta).
          type: [number, 'null']
        n0:
          description: First reduced jump row; null when none.
          type: [integer, 'null']
          minimum: 1
        epsilon_target:
          type: [number, 'null']
        epsilon_achieved:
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
        thickness:
          description: The thickness stations held, with thickness before and after.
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
        qp_solves:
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
