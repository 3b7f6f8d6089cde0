# tests for src/search
