# vgyro-cli
