# Host-side simulator: world model, experiments, device emulators. Links the same algorithm
# sources as the firmware and only the drivers' codecs (never their transports).
add_subdirectory(emulators)
add_subdirectory(world)
add_subdirectory(experiment)
add_subdirectory(sil)
add_subdirectory(report)
add_subdirectory(cli)
