# The a2ml-tamp HTTP service. `docker compose up` builds the image from the Dockerfile
# and serves POST /plan on port 8000 (see the README, "HTTP service").
services:
  a2ml-tamp:
    build: .
    image: a2ml-tamp:latest
    ports:
      - "8000:8000"
    command: ["a2ml-tamp", "serve", "--host", "0.0.0.0", "--port", "8000", "--workers", "2"]
    restart: unless-stopped
