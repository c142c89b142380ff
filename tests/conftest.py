def pytest_addoption(parser):
    parser.addoption(
        "--update-snapshots",
        action="store_true",
        help="rewrite the snapshot baselines in tests/snapshots instead of comparing with them",
    )
