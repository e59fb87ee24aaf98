"""One module per `franklin` subcommand group."""
