# The IKG-MARL API image: Python 3.11 with the locked dependencies (uv.lock).
FROM python:3.11-slim

# The uv that wrote uv.lock; `--frozen` installs exactly the lock.
ARG UV_VERSION=0.13.8
RUN pip install --no-cache-dir "uv==${UV_VERSION}"

ENV UV_COMPILE_BYTECODE=1 \
    UV_LINK_MODE=copy \
    UV_PROJECT_ENVIRONMENT=/app/.venv \
    PYTHONDONTWRITEBYTECODE=1 \
    PYTHONUNBUFFERED=1 \
    PATH="/app/.venv/bin:${PATH}"

WORKDIR /app

# Dependencies first, so code edits do not reinstall them.
COPY pyproject.toml uv.lock ./
RUN uv sync --frozen --no-dev --no-install-project --compile-bytecode

COPY . .
RUN uv sync --frozen --no-dev --compile-bytecode \
    && useradd --create-home --uid 10001 ikg \
    && mkdir -p /app/var \
    && chown -R ikg:ikg /app/var

USER ikg
EXPOSE 8000
CMD ["ikg", "serve", "--host", "0.0.0.0", "--port", "8000"]
