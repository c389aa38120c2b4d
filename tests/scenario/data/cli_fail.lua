-- Finishes a run, then fails: must leave no output.
local r = arfds.load("cli_model.yaml"):run{}
r:record{signals = {"cmd"}}
r:go(1)
error("deliberate failure")
