# Problems redocly lint is told to ignore, one by one (see redocly.yaml for
# the rules turned off as a whole).
openapi.yaml:
  # Used through x-unrouted-responses (the answer to a listed path with a
  # method it does not list), which no operation can reference.
  no-unused-components:
    - '#/components/responses/MethodNotAllowed'
