# Add @NAME@ to the scenario's output sinks (the `outputs:` map of a scenario):
outputs:
  sinks:
    - plugin: output.json
    - plugin: @NAME@
      params: {file: @MODEL@.txt}
